// SPDX-License-Identifier: Apache-2.0
// The total-Lagrangian SPH formulation (sph: {formulation: total-lagrangian}; see
// src/sph/total_lagrangian.cpp): its deformation gradient, conservation, the penalty stonewall
// and the elastic-plastic piston. The Verney implosion is in test_verney.cpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "support/deck.hpp"
#include "support/wall_rebound.hpp"

using namespace shatter;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// An elastic steel block, 3D, with a symmetry plane x = 0 (its images are mirrors in the
// reference configuration) and free surfaces elsewhere.
constexpr const char* kBlock = R"(
problem: tl-block
dimension: 3
end_time: 1 us
bodies:
  block:
    material: {density: 7850 kg/m^3, elastic: {young_modulus: 200 GPa, poisson_ratio: 0.3}, eos: {type: linear}, strength: {type: elastic}}
    resolution: 1 mm
    box: {min: [-6 mm, 0, 0], max: [6 mm, 5 mm, 4 mm]}
boundaries:
  - {type: symmetry, plane: x = 0}
sph: {formulation: total-lagrangian}
)";

template <int Dim>
double energyOf(const sph::Solver<Dim>& s) {
  const auto t = s.totals();
  return t.kinetic + t.internal + s.budgets().hourglassWork - s.boundaryWork();
}

}  // namespace

// The corrected reference gradient is exact for every linear field: a velocity v = v0 + L x
// gives the velocity gradient L, and positions x = A X the density rho_0 / det A, at every
// particle, the free surfaces and the symmetry plane included.
TEST(TotalLagrangian, DeformationGradientIsExactForAnyLinearMotion) {
  auto solver = buildSolver<3>(test::deckFromText(kBlock));
  auto& p = solver.particles();
  Mat<3> L;
  L << 0.3, -1.2, 0.5, 2.0, -0.7, 0.1, -0.4, 0.9, 1.1;
  L *= 1e3;  // 1/s
  // Symmetric about x = 0: v_x odd in x, v_y and v_z even in x.
  L(0, 1) = L(0, 2) = L(1, 0) = L(2, 0) = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) p.v[i] = p.vStar[i] = Vec<3>(0, 1, -2) + L * p.x[i];
  solver.initialise();
  double worst = 0;
  for (std::size_t i = 0; i < p.nReal; ++i)
    worst = std::max(worst, (p.gradV[i] - L).norm() / L.norm());
  std::printf("total-Lagrangian velocity gradient: worst relative error %.1e over %zu particles\n",
              worst, p.nReal);
  EXPECT_LT(worst, 1e-10);

  Mat<3> A;
  A << 1.05, 0.0, 0.0, 0.0, 0.97, 0.02, 0.0, -0.03, 1.01;
  for (std::size_t i = 0; i < p.nReal; ++i) p.x[i] = A * p.x[i];
  solver.evaluate(solver.time(), 0.0);
  double worstRho = 0;
  for (std::size_t i = 0; i < p.nReal; ++i)
    worstRho = std::max(worstRho, std::abs(p.rho[i] * A.determinant() / 7850 - 1));
  std::printf("total-Lagrangian density under x = A X: worst relative error %.1e\n", worstRho);
  EXPECT_LT(worstRho, 1e-10);
}

// A free elastic block, spinning and flying, 2000 steps: the pair forces are antisymmetric, so
// momentum holds to round-off; energy (the hourglass work included) to the time integration's
// error.
TEST(TotalLagrangian, SpinningBlockConservesMomentumAndEnergy) {
  const std::string deck = replaced(kBlock, "  - {type: symmetry, plane: x = 0}\n", "  []\n");
  auto solver = buildSolver<3>(test::deckFromText(deck));
  auto& p = solver.particles();
  const Vec<3> omega(2000, -1000, 3000);  // rad/s: 37 m/s at the corners
  for (std::size_t i = 0; i < p.nReal; ++i)
    p.v[i] = p.vStar[i] = Vec<3>(5, 0, -3) + omega.cross(p.x[i]);
  solver.initialise();
  const auto t0 = solver.totals();
  const double e0 = energyOf(solver);
  for (int k = 0; k < 2000; ++k) solver.step();
  const auto t = solver.totals();
  const double momentum = (t.momentum - t0.momentum).norm() / t0.momentumScale;
  const double energy = std::abs(energyOf(solver) - e0) / e0;
  std::printf(
      "spinning total-Lagrangian block, %zu particles, 2000 steps: momentum %.1e, energy %.1e, "
      "hourglass work %.1e of the energy\n",
      p.nReal, momentum, energy, solver.budgets().hourglassWork / e0);
  EXPECT_LT(momentum, 1e-12);
  EXPECT_LT(energy, 1e-3);
}

// The rod of test_walls.cpp (20 mm elastic steel, Poisson ratio 0, at 10 m/s) on a standing
// penalty stonewall: the wall's impulse is the rod's momentum change, it never pulls, energy
// (with the spring's work as boundary work) holds, and the rod leaves at nearly its speed.
TEST(TotalLagrangian, StonewallPushesTheRodBackAndKeepsItsEnergy) {
  auto solver = buildSolver<1>(test::deckFromText(std::string(test::kRodOnStonewall) +
                                                  "sph: {formulation: total-lagrangian}\n"));
  const test::WallRebound r = test::reboundFromWall(solver, 16e-6, energyOf<1>);
  const double e0 = 0.5 * 7850 * 20e-3 * 10 * 10;  // the rod's kinetic energy, J/m^2
  const double v = test::meanVelocity(solver);
  const double contact = 2 * 20e-3 / std::sqrt(200e9 / 7850);
  std::printf(
      "total-Lagrangian rod on a stonewall: worst energy error %.2e, impulse / momentum change "
      "1 %+.1e, released at %.3f us (2 L / c = %.3f us), rebound %.3f m/s (%.1f %% lost; "
      "viscous heating %.1f %%, hourglass %.1f %% of the energy)\n",
      r.worstEnergy, r.impulse / r.momentumChange - 1, r.released * 1e6, contact * 1e6, v,
      100 * (1 - v / 10), 100 * solver.budgets().viscousWork / e0,
      100 * solver.budgets().hourglassWork / e0);
  EXPECT_LT(r.worstEnergy, 5e-3);
  EXPECT_NEAR(r.impulse / r.momentumChange, 1.0, 1e-12);
  EXPECT_GE(r.leastForce, 0.0);
  EXPECT_GT(r.released, 0.0);
  EXPECT_EQ(solver.wallForces()[0].normal, 0.0);
  EXPECT_GT(v, 0.0);
}
