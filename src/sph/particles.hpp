// SPDX-License-Identifier: Apache-2.0
// Particle storage of the SPH solver: structure of arrays, real particles first, then ghost
// (mirror) particles that boundaries append each step.
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "material/point.hpp"

namespace shatter::sph {

template <int Dim>
struct Particles {
  // Per particle, real and ghost.
  std::vector<Vec<Dim>> x, v;
  std::vector<Vec<Dim>> vStar;  // velocity predicted at the end of the step (energy, viscosity)
  std::vector<double> m, rho, h, cs;
  std::vector<double> alpha;  // linear artificial viscosity coefficient of the particle
  std::vector<PointState> state;
  std::vector<std::int32_t> material, body;
  std::vector<Mat<Dim>> R;  // artificial stress (only when enabled)
  // Per real particle.
  std::vector<std::int64_t> id;
  std::vector<Vec<Dim>> a, xsph;
  std::vector<double> de, spacing;  // energy rate; initial lattice spacing (cell size), m
  std::vector<Vec<Dim>> xBuild;     // position when the neighbour lists were last built
  std::vector<double> hBuild;       // smoothing length then
  std::vector<Mat<Dim>> gradV;
  std::vector<double> muMax;  // largest viscosity mu over neighbours (time step)

  std::size_t nReal = 0;
  std::size_t size() const { return x.size(); }

  // Applies f(name, field) to each per-particle field that is carried by real and ghost
  // particles. The names are the fields' dataset names in a checkpoint.
  template <class F>
  void forEachSharedField(F&& f) {
    f("x", x), f("v", v), f("v_star", vStar), f("m", m), f("rho", rho), f("h", h), f("cs", cs),
        f("alpha", alpha), f("state", state), f("material", material), f("body", body);
  }
  // Applies f(name, field) to each field that only real particles carry and that persists
  // between steps.
  template <class F>
  void forEachRealField(F&& f) {
    f("id", id), f("a", a), f("xsph", xsph), f("de", de), f("spacing", spacing),
        f("x_build", xBuild), f("h_build", hBuild);
  }

  void resizeGhosts(std::size_t total) {
    forEachSharedField([&](const char*, auto& field) { field.resize(total); });
  }

  // Appends one real particle (only valid while there are no ghosts).
  void addReal(const Vec<Dim>& pos, const Vec<Dim>& vel, double mass, double density,
               double smoothing, double dx, const PointState& s, int mat, int bod,
               std::int64_t globalId) {
    x.push_back(pos), v.push_back(vel), vStar.push_back(vel), m.push_back(mass),
        rho.push_back(density);
    h.push_back(smoothing), cs.push_back(0.0), alpha.push_back(0.0);
    state.push_back(s), material.push_back(mat);
    body.push_back(bod), id.push_back(globalId), a.push_back(Vec<Dim>::Zero());
    xsph.push_back(Vec<Dim>::Zero()), de.push_back(0.0), spacing.push_back(dx);
    xBuild.push_back(pos), hBuild.push_back(smoothing);
    nReal = x.size();
  }
};

}  // namespace shatter::sph
