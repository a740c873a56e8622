// SPDX-License-Identifier: Apache-2.0
// The material examples run in the SPH solver: stable, conserving momentum and energy, and doing
// what they show (coarser, shorter copies of examples/*.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/deck.hpp"

using namespace shatter;

namespace {

std::string example(const std::string& name,
                    std::initializer_list<std::pair<std::string, std::string>> edits) {
  std::ifstream in(std::string(SHATTER_SOURCE_DIR) + "/examples/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string deck = ss.str();
  for (const auto& [from, to] : edits) {
    const std::size_t k = deck.find(from);
    EXPECT_NE(k, std::string::npos) << name << " no longer contains '" << from << "'";
    if (k != std::string::npos) deck.replace(k, from.size(), to);
  }
  return deck;
}

// Builds and runs a deck to its end time, checking that momentum is conserved to round-off and
// total energy (kinetic + internal, which holds plastic work, heat and detonation energy) to
// 0.5 %; returns the solver for the example's own checks.
sph::Solver<2> runConserving(const Config& cfg) {
  auto solver = buildSolver<2>(cfg);
  solver.initialise();
  const auto t0 = solver.totals();
  test::advanceTo(solver, cfg.endTime);
  const auto t = solver.totals();
  const double e0 = t0.kinetic + t0.internal;
  const double scale = std::max(t0.momentumScale, t.momentumScale);
  EXPECT_LT((t.momentum - t0.momentum).norm() / scale, 1e-12);
  EXPECT_LT(std::abs(t.kinetic + t.internal - e0) / e0, 5e-3);
  return solver;
}

}  // namespace

TEST(ImpactExamples, SteelSphereIntoAluminaIsStableAndConservative) {
  const Config cfg = test::deckFromText(
      example("steel-sphere-into-alumina.yaml", {{"end_time: 12 us", "end_time: 5 us"},
                                                 {"resolution: 0.2 mm", "resolution: 0.4 mm"},
                                                 {"resolution: 0.2 mm", "resolution: 0.4 mm"}}));
  auto solver = runConserving(cfg);
  const auto& p = solver.particles();
  double damaged = 0, tile = 0, sphereMomentum = 0, sphereMass = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    if (p.body[i] == 1) tile += 1, damaged += p.state[i].damage > 0.99;
    if (p.body[i] == 0) sphereMomentum += p.m[i] * p.v[i][1], sphereMass += p.m[i];
  }
  EXPECT_GT(damaged / tile, 0.01);                     // the tile comminutes under the sphere
  EXPECT_GT(sphereMomentum / sphereMass, -0.9 * 800);  // and slows the sphere
}

// The axisymmetric example (r, z) = (x, y) at 0.5 mm, the first 30 us of its 80.
TEST(ImpactExamples, TaylorBarMushroomsAndHeats) {
  const Config cfg = test::deckFromText(example(
      "taylor-bar-copper-axisymmetric.yaml",
      {{"end_time: 80 us", "end_time: 30 us"}, {"resolution: 0.25 mm", "resolution: 0.5 mm"}}));
  auto solver = buildSolver<2>(cfg);
  solver.initialise();
  test::advanceTo(solver, cfg.endTime);
  const auto& p = solver.particles();
  double top = 0, widest = 0, maxEps = 0, maxT = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    top = std::max(top, p.x[i][1]);
    if (p.x[i][1] < 2e-3) widest = std::max(widest, std::abs(p.x[i][0]));
    maxEps = std::max(maxEps, p.state[i].eps_p);
    maxT = std::max(maxT, p.state[i].temperature);
  }
  EXPECT_LT(top, 0.9 * 25.4e-3);    // shortened
  EXPECT_GT(widest, 1.2 * 3.8e-3);  // mushroomed foot
  EXPECT_GT(maxEps, 0.3);
  EXPECT_GT(maxT, 294 + 20);  // adiabatic heating at the foot
}

TEST(ImpactExamples, SteelSphereIntoConcreteIsStableAndCrushes) {
  const Config cfg = test::deckFromText(
      example("steel-sphere-into-concrete.yaml", {{"end_time: 40 us", "end_time: 15 us"},
                                                  {"resolution: 0.5 mm", "resolution: 1 mm"},
                                                  {"resolution: 0.5 mm", "resolution: 1 mm"}}));
  auto solver = runConserving(cfg);
  const auto& p = solver.particles();
  double crushed = 0, failed = 0, sphereMomentum = 0, sphereMass = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    if (p.body[i] == 1) {
      const int muMax = cfg.materials[p.material[i]].historySlot(HistoryQuantity::CompactionMuMax);
      crushed += p.state[i].history[muMax] > 0.001, failed += p.state[i].damage > 0.99;
    }
    if (p.body[i] == 0) sphereMomentum += p.m[i] * p.v[i][1], sphereMass += p.m[i];
  }
  std::printf("sphere into concrete: %.0f crushed, %.0f failed particles, sphere at %.1f m/s\n",
              crushed, failed, sphereMomentum / sphereMass);
  EXPECT_GT(crushed, 10);  // compaction beyond mu_crush under the sphere
  EXPECT_GT(failed, 10);
  EXPECT_GT(sphereMomentum / sphereMass, -0.95 * 483);  // the slab slows the sphere
}

TEST(ImpactExamples, ExplosiveCasingExpandsBelowTheGurneyVelocity) {
  const Config cfg = test::deckFromText(
      example("tnt-in-steel-casing.yaml", {{"resolution: 0.25 mm", "resolution: 0.5 mm"},
                                           {"resolution: 0.25 mm", "resolution: 0.5 mm"}}));
  auto solver = runConserving(cfg);  // energy includes the detonation energy
  const auto& p = solver.particles();
  double casingMass = 0, radialMomentum = 0, chargeMass = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    if (p.body[i] == 0) chargeMass += p.m[i];
    if (p.body[i] != 1) continue;
    casingMass += p.m[i];
    radialMomentum += p.m[i] * p.v[i].dot(p.x[i].normalized());
  }
  // Gurney's cylinder formula v = sqrt(2E) (M/C + 1/2)^-1/2 with sqrt(2E) = 2.44 km/s for TNT
  // (Kennedy 1970, Sandia SC-RR-70-790; Cooper, Explosives Engineering, 1996, table 27.1) is the
  // terminal velocity of a fully expanded casing; a casing at 12 us is still accelerating, and
  // SPH smears the gas-casing interface, so the mean radial speed lies below it.
  const double gurney = 2440.0 / std::sqrt(casingMass / chargeMass + 0.5);
  const double v = radialMomentum / casingMass;
  std::printf("casing: M/C = %.2f, mean radial speed %.0f m/s, Gurney %.0f m/s (%.2f)\n",
              casingMass / chargeMass, v, gurney, v / gurney);
  EXPECT_GT(v, 0.7 * gurney);
  EXPECT_LT(v, 1.05 * gurney);
}

TEST(ImpactExamples, SphereIntoGeopolymerPanelIsStableAndDamagesThePanel) {
  const Config cfg = test::deckFromText(example("sphere-through-geopolymer-panel.yaml",
                                                {{"end_time: 60 us", "end_time: 20 us"},
                                                 {"resolution: 0.5 mm", "resolution: 1 mm"},
                                                 {"resolution: 0.5 mm", "resolution: 1 mm"}}));
  auto solver = runConserving(cfg);
  const auto& p = solver.particles();
  double failed = 0, sphereMomentum = 0, sphereMass = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    if (p.body[i] == 1) failed += p.state[i].damage > 0.5;
    if (p.body[i] == 0) sphereMomentum += p.m[i] * p.v[i][1], sphereMass += p.m[i];
  }
  std::printf("sphere into geopolymer: %.0f panel particles with D > 0.5, sphere at %.1f m/s\n",
              failed, sphereMomentum / sphereMass);
  EXPECT_GT(failed, 10);
  EXPECT_GT(sphereMomentum / sphereMass, -0.95 * 483);  // the panel slows the sphere
}

TEST(ImpactExamples, TillotsonGraniteImpactIsStableAndConservative) {
  const Config cfg = test::deckFromText(
      example("granite-impact-tillotson.yaml", {{"end_time: 8 us", "end_time: 4 us"},
                                                {"resolution: 0.25 mm", "resolution: 0.5 mm"},
                                                {"resolution: 0.25 mm", "resolution: 0.5 mm"}}));
  auto solver = runConserving(cfg);
  const auto& p = solver.particles();
  double cracked = 0;
  for (std::size_t i = 0; i < p.nReal; ++i)
    if (p.body[i] == 1) cracked += p.state[i].damage > 0.99;
  EXPECT_GT(cracked, 100);  // radial and spall cracking of the block
}
