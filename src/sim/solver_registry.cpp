// SPDX-License-Identifier: Apache-2.0
#include "sim/solver_registry.hpp"

#include <map>

#include "fdem/build.hpp"
#include "fem/build.hpp"
#include "sim/setup.hpp"
#include "sph/body.hpp"

namespace shatter {

namespace {

template <int Dim>
std::unique_ptr<BodySolver<Dim>> buildSph(const Config& cfg, const std::vector<int>& bodies,
                                          std::int64_t firstId) {
  auto solver = std::make_unique<sph::SphBodies<Dim>>(buildSolver<Dim>(cfg, bodies, firstId));
  // Finite elements of materials that erode into particles become this solver's particles.
  for (const auto& b : cfg.bodies)
    if (b.solver == "fem" && cfg.materials[b.material].erosion.toParticles) solver->setAdopts(true);
  return solver;
}

template <int Dim>
std::unique_ptr<BodySolver<Dim>> buildFdem(const Config& cfg, const std::vector<int>& bodies,
                                           std::int64_t firstId) {
  if constexpr (Dim == 2) {
    return fdem::buildSolver(cfg, bodies, firstId);
  } else {
    throw InputError("solver fdem runs in plane strain: the deck needs dimension: 2",
                     cfg.bodies[bodies.front()].where);
  }
}

template <int Dim>
std::unique_ptr<BodySolver<Dim>> buildFem(const Config& cfg, const std::vector<int>& bodies,
                                          std::int64_t firstId) {
  if constexpr (Dim >= 2) {
    return fem::buildSolver<Dim>(cfg, bodies, firstId);
  } else {
    throw InputError(
        "solver fem runs in 2D (quad4, plane strain or axisymmetric) or 3D (hex8): "
        "the deck needs dimension: 2, axisymmetric or 3",
        cfg.bodies[bodies.front()].where);
  }
}

std::map<std::string, SolverEntry>& registry() {
  static std::map<std::string, SolverEntry> entries = [] {
    std::map<std::string, SolverEntry> m;
    m["sph"] = {"sph",
                "smoothed particle hydrodynamics for solids",
                sph::SphBodies<3>::fieldNames(),
                buildSph<1>,
                buildSph<2>,
                buildSph<3>};
    m["fdem"] = {"fdem",
                 "combined finite-discrete elements: triangles, cohesive joints, contact (2D)",
                 fdem::Solver::fieldNames(),
                 buildFdem<1>,
                 buildFdem<2>,
                 buildFdem<3>};
    m["fem"] = {
        "fem",
        "explicit Lagrangian finite elements: hex8 (3D), quad4 (2D, axisymmetric), one-point, "
        "hourglass control",
        fem::Solver<3>::fieldNames(),
        buildFem<1>,
        buildFem<2>,
        buildFem<3>};
    return m;
  }();
  return entries;
}

}  // namespace

void registerSolver(SolverEntry entry) {
  auto name = entry.name;
  registry()[name] = std::move(entry);
}

const SolverEntry* findSolver(const std::string& name) {
  const auto& r = registry();
  const auto it = r.find(name);
  return it == r.end() ? nullptr : &it->second;
}

std::string solverNames() {
  std::string names;
  for (const auto& [name, entry] : registry()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace shatter
