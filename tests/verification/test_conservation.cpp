// Conservation in a two-body impact: linear momentum to round-off, energy to 0.5 % for an elastic
// collision (no boundaries, no failure).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/deck.hpp"

using namespace shatter;

namespace {

constexpr const char* kDeck = R"(
problem: elastic-collision
dimension: 2
end_time: 40 us
bodies:
  ball:
    material: {density: 7850 kg/m^3, elastic: {young_modulus: 200 GPa, poisson_ratio: 0.29}, eos: {type: linear}, strength: {type: elastic}}
    resolution: 0.5 mm
    sphere: {center: [0, 6.5 mm], radius: 5 mm}
    velocity: [10 m/s, -100 m/s]
  plate:
    material: {density: 2700 kg/m^3, elastic: {young_modulus: 70 GPa, poisson_ratio: 0.33}, eos: {type: linear}, strength: {type: elastic}}
    resolution: 0.5 mm
    box: {min: [-15 mm, -6 mm], max: [15 mm, 1 mm]}
)";

}  // namespace

TEST(Conservation, MomentumAndEnergyInAnElasticImpact) {
  auto solver = buildSolver<2>(test::deckFromText(kDeck));
  solver.initialise();
  const auto t0 = solver.totals();
  const double e0 = t0.kinetic + t0.internal;
  double worstEnergy = 0, worstMomentum = 0;
  while (solver.time() < 40e-6) {
    solver.step();
    const auto t = solver.totals();
    worstEnergy = std::max(worstEnergy, std::abs(t.kinetic + t.internal - e0) / e0);
    worstMomentum = std::max(worstMomentum, (t.momentum - t0.momentum).norm() / t0.momentumScale);
  }
  // The ball must actually have hit the plate: kinetic energy went into strain energy.
  const auto t = solver.totals();
  EXPECT_GT(t.internal, 0.05 * e0);
  std::printf("elastic impact: worst relative momentum error %.2e, energy error %.2e\n",
              worstMomentum, worstEnergy);
  EXPECT_LT(worstMomentum, 1e-12);
  EXPECT_LT(worstEnergy, 5e-3);
}
