// SPDX-License-Identifier: Apache-2.0
// Morris & Monaghan's time-dependent artificial viscosity (sph: {viscosity_switch:
// morris-monaghan}): each particle's alpha decays to its floor over tau = h / (0.1 c) where
// nothing compresses, rises where a wave compresses the material and stays within its bounds; the
// rod of test_walls.cpp then rebounds from a stonewall with less of its energy left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/deck.hpp"

using namespace shatter;

namespace {

// The elastic steel rod of test_walls.cpp (Poisson ratio 0, 20 mm, 10 m/s onto a standing
// stonewall), with the switch and a spacing to be filled in.
std::string rodDeck(const std::string& resolution, const std::string& velocity) {
  return R"(
problem: rod-with-switch
dimension: 1
end_time: 16 us
bodies:
  rod:
    material: {density: 7850 kg/m^3, elastic: {young_modulus: 200 GPa, poisson_ratio: 0.0}, eos: {type: linear}, strength: {type: elastic}}
    resolution: )" +
         resolution + R"(
    box: {min: [0], max: [20 mm]}
    velocity: [)" +
         velocity + R"(]
boundaries:
  - {type: stonewall, plane: x = 0, name: anvil}
sph: {viscosity_switch: morris-monaghan}
)";
}

}  // namespace

// A rod at rest: div v = 0, sound speed and h stay what they were, so d alpha / dt =
// -(alpha - alpha_min) / tau integrates to alpha_min + (alpha_0 - alpha_min) exp(-t / tau) for
// every particle, to round-off.
TEST(ViscositySwitch, AlphaDecaysToItsFloorWhereNothingCompresses) {
  auto solver = buildSolver<1>(test::deckFromText(rodDeck("0.25 mm", "0 m/s")));
  solver.initialise();
  auto& p = solver.particles();
  const double alphaMin = solver.options().alphaMin, alphaMax = solver.options().alpha;
  EXPECT_EQ(p.alpha[0], alphaMin);  // a switch starts at its floor
  std::fill(p.alpha.begin(), p.alpha.begin() + static_cast<std::ptrdiff_t>(p.nReal), alphaMax);
  const std::size_t mid = p.nReal / 2;
  const double tau = p.h[mid] / (solver.options().switchDecay * p.cs[mid]);
  while (solver.time() < 2 * tau) solver.step();
  const double expected = alphaMin + (alphaMax - alphaMin) * std::exp(-solver.time() / tau);
  std::printf("switch at rest: alpha %.6f after %.2f tau (expected %.6f)\n", p.alpha[mid],
              solver.time() / tau, expected);
  EXPECT_NEAR(p.alpha[mid], expected, 1e-12);
}

// The rod's impact at 1000 m/s (strain v / c = 0.2) sends a strong compression wave up the rod:
// alpha rises at its front, toward (alpha_min / tau + D alpha) / (1 / tau + D) with D = -div v,
// never leaves [alpha_min, alpha], and falls back behind the front, where the material moves
// uniformly. (At 10 m/s, strain 0.002, D tau is 0.01 and alpha stays within 1 % of its floor:
// the switch leaves weak waves almost inviscid.) It reaches about 0.25 at this front, a quarter of
// its bound: the source follows |div v|, which the front's width keeps at about v / (4 dx). The
// material behind the front rings at +-20 % of the impact speed, where alpha = 1 leaves it
// smooth: the price of the switch in strong waves (ElasticWaves.SymmetricPlateImpact, with the
// switch, reads the plateau 4 % low).
TEST(ViscositySwitch, AlphaRisesAtTheWaveFrontAndStaysWithinItsBounds) {
  auto solver = buildSolver<1>(test::deckFromText(rodDeck("0.25 mm", "-1000 m/s")));
  solver.initialise();
  const auto& p = solver.particles();
  const double alphaMin = solver.options().alphaMin, alphaMax = solver.options().alpha;
  double lowest = alphaMax, highest = 0;
  while (solver.time() < 2e-6) {  // the front is near mid-rod
    solver.step();
    for (std::size_t i = 0; i < p.nReal; ++i)
      lowest = std::min(lowest, p.alpha[i]), highest = std::max(highest, p.alpha[i]);
  }
  // The front: the last particle the wave has brought to half the impact speed.
  double front = 0;
  for (std::size_t i = 0; i < p.nReal; ++i)
    if (p.v[i][0] > -500.0) front = std::max(front, p.x[i][0]);
  double atFront = 0, behind = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    if (std::abs(p.x[i][0] - front) < 1e-3) atFront = std::max(atFront, p.alpha[i]);
    if (p.x[i][0] > 2e-3 && p.x[i][0] < front - 4e-3) behind = std::max(behind, p.alpha[i]);
  }
  std::printf("switch in the rod: alpha at the front %.3f, behind it %.3f, range [%.3f, %.3f]\n",
              atFront, behind, lowest, highest);
  EXPECT_GE(lowest, alphaMin);
  EXPECT_LE(highest, alphaMax);
  EXPECT_GT(atFront, 2 * alphaMin);  // the compression raised it
  EXPECT_LT(behind, atFront);        // and it decays once the front has passed
}

// One-dimensional elasticity: the rod leaves the wall after 2 L / c at the speed it came with.
// The discrete rod leaves with part of its energy behind: heat from the viscosity and ringing of
// the lattice. The deficit falls with the spacing (about as dx^0.6 with the switch, dx^0.5 with
// a constant alpha = 1: 4.2, 1.6, 0.75 % at 0.25, 0.0625 and 0.0156 mm with the switch; 7.3, 3.6
// and 1.8 % without). At 1280 particles it is within 1 % of the incoming speed, with the
// energy within 0.5 %.
TEST(ViscositySwitch, RodReboundsFromAStonewallWithinOnePercentOfItsSpeed) {
  auto solver = buildSolver<1>(test::deckFromText(rodDeck("0.015625 mm", "-10 m/s")));
  solver.initialise();
  const auto e = [&] {
    const auto t = solver.totals();
    return t.kinetic + t.internal - solver.boundaryWork();
  };
  const double e0 = e();
  double worst = 0;
  while (solver.time() < 16e-6) {
    solver.step();
    worst = std::max(worst, std::abs(e() - e0) / e0);
  }
  const double v = test::meanVelocity(solver);
  std::printf(
      "switch, rod of 1280 particles on a stonewall: rebound %.4f m/s of 10 m/s (%+.2f %%), "
      "worst energy error %.1e, viscous heating %.2f %% of the energy\n",
      v, 100 * (v / 10 - 1), worst, 100 * solver.budgets().viscousWork / e0);
  EXPECT_EQ(solver.wallForces()[0].normal, 0.0);  // it left the wall
  EXPECT_NEAR(v / 10.0, 1.0, 0.01);
  EXPECT_LT(worst, 5e-3);
}
