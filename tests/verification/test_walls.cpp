// SPDX-License-Identifier: Apache-2.0
// Walls in the SPH solver: the stonewall (a rigid wall that pushes and never pulls, standing or
// moving), and the work a fixed (no-slip) plane does, which the energy balance now carries.
#include <gtest/gtest.h>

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

double energyOf(const sph::Solver<1>& s) {
  const auto t = s.totals();
  return t.kinetic + t.internal - s.boundaryWork();
}

}  // namespace

TEST(Walls, StonewallPushesTheRodBackAndKeepsItsEnergy) {
  auto solver = buildSolver<1>(test::deckFromText(test::kRodOnStonewall));
  const test::WallRebound r = test::reboundFromWall(solver, 16e-6, energyOf);
  const double worstEnergy = r.worstEnergy, impulse = r.impulse, released = r.released;
  const double momentumChange = r.momentumChange, leastForce = r.leastForce;
  const double v = test::meanVelocity(solver);
  const double c = std::sqrt(200e9 / 7850), contact = 2 * 20e-3 / c;
  std::printf(
      "rod on a stonewall: worst energy error %.2e, impulse %.6e vs momentum change %.6e N s/m^2, "
      "released at %.3f us (2 L / c = %.3f us), rebound %.3f m/s of 10 m/s (%.1f %% lost)\n",
      worstEnergy, impulse, momentumChange, released * 1e6, contact * 1e6, v, 100 * (1 - v / 10));
  EXPECT_LT(worstEnergy, 5e-3);
  EXPECT_NEAR(impulse / momentumChange, 1.0, 1e-12);  // the rod's momentum came from the wall
  EXPECT_GE(leastForce, 0.0);                         // the wall never pulls
  EXPECT_GT(released, 0.0);                           // the rod left the wall
  EXPECT_EQ(solver.wallForces()[0].normal, 0.0);      // and stays off it
  EXPECT_GT(v, 0.0);                                  // moving away
  // Where the lost kinetic energy went: an elastic rod does no plastic work; the artificial
  // viscosity heated it, and the rest rings in it as elastic energy.
  const auto& budgets = solver.budgets();
  const double internal = solver.totals().internal;
  std::printf("rod on a stonewall: internal %.1f J/m^2, of which viscous heating %.1f (%.0f %%)\n",
              internal, budgets.viscousWork, 100 * budgets.viscousWork / internal);
  EXPECT_EQ(budgets.plasticWork, 0.0);
  EXPECT_GT(budgets.viscousWork, 0.0);
  EXPECT_LE(budgets.viscousWork, internal);
}

// A roller holds the same rod in tension once the reflected wave returns: it never lets go. The
// rod is then a fixed-free bar, its mean velocity swinging from -10 m/s (t = 0) through +10 m/s
// (2 L / c) back to -10 m/s (4 L / c), through 0 at 3 L / c; a rod that left a stonewall keeps
// moving away.
TEST(Walls, RollerHoldsWhatAStonewallLetsGo) {
  std::string deck = test::kRodOnStonewall;
  const std::string wall = "{type: stonewall, plane: x = 0, name: anvil}";
  deck.replace(deck.find(wall), wall.size(), "{type: roller, plane: x = 0}");
  const double t = 3 * 20e-3 / std::sqrt(200e9 / 7850);
  auto roller = buildSolver<1>(test::deckFromText(deck));
  auto stonewall = buildSolver<1>(test::deckFromText(test::kRodOnStonewall));
  roller.initialise(), stonewall.initialise();
  test::advanceTo(roller, t), test::advanceTo(stonewall, t);
  std::printf("at 3 L / c: rod on a roller %.3f m/s, on a stonewall %.3f m/s\n",
              test::meanVelocity(roller), test::meanVelocity(stonewall));
  EXPECT_LT(std::abs(test::meanVelocity(roller)), 2.0);  // held (1D theory: 0)
  EXPECT_GT(test::meanVelocity(stonewall), 9.0);         // free (1D theory: 10 m/s)
}

// The elastic-plastic piston (uniaxial strain) of LANL ExactPack's ep_piston, with its default
// parameters (shared/VALIDATION.md): a stonewall moving at 100 m/s into a von Mises rod with a
// Mie-Grueneisen EOS drives an elastic precursor (about 6520 m/s) and a plastic wave (about
// 5506 m/s) with the pressure 1.446 GPa behind it. The fronts are where the velocity crosses the
// middle of each jump; their speeds come from two times, so the start-up offset cancels.
// `sph` is the deck's sph block ("" for the example's own).
void checkPiston(const std::string& sph) {
  std::ifstream in(std::string(SHATTER_SOURCE_DIR) + "/examples/piston-elastic-plastic-1d.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const Config cfg = test::deckFromText(ss.str() + sph);
  auto solver = buildSolver<1>(cfg);
  solver.initialise();
  struct Front {
    double elastic, plastic, pressure, precursor;
  };
  auto fronts = [&]() {
    const auto& p = solver.particles();
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < p.nReal; ++i) order.emplace_back(p.x[i][0], i);
    std::sort(order.begin(), order.end());
    auto v = [&](std::size_t k) { return p.v[order[k].second][0]; };
    auto x = [&](std::size_t k) { return order[k].first; };
    // The last crossing of `level`, interpolated between particles.
    auto crossing = [&](double level) {
      std::size_t k = order.size() - 1;
      while (k > 0 && v(k) <= level) --k;
      return x(k) + (v(k) - level) / (v(k) - v(k + 1)) * (x(k + 1) - x(k));
    };
    // The precursor's particle velocity: the median between the two fronts.
    const double mid = crossing(60.0);
    std::vector<double> between, behind;
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (x(k) > mid + 0.6e-3 && v(k) > 5 && v(k) < 50) between.push_back(v(k));
      if (x(k) > 2e-3 && x(k) < mid - 1e-3) behind.push_back(p.state[order[k].second].p);
    }
    std::nth_element(between.begin(), between.begin() + between.size() / 2, between.end());
    std::nth_element(behind.begin(), behind.begin() + behind.size() / 2, behind.end());
    const double vHel = between[between.size() / 2];
    return Front{crossing(0.5 * vHel), crossing(0.5 * (vHel + 100.0)), behind[behind.size() / 2],
                 vHel};
  };
  test::advanceTo(solver, 1.5e-6);
  const Front a = fronts();
  test::advanceTo(solver, 2.5e-6);
  const Front b = fronts();
  const double elastic = (b.elastic - a.elastic) / 1e-6, plastic = (b.plastic - a.plastic) / 1e-6;
  const auto t = solver.totals();
  const double work = solver.boundaryWork();
  const double balance = (t.kinetic + t.internal - work) / work;
  std::printf(
      "piston: elastic wave %.0f m/s (6520), plastic wave %.0f m/s (5506), pressure %.4f GPa "
      "(1.446), precursor %.1f m/s; wall work %.4e J/m^2, balance %.1e\n",
      elastic, plastic, b.pressure / 1e9, b.precursor, work, balance);
  EXPECT_NEAR(elastic / 6520.0, 1.0, 0.02);
  EXPECT_NEAR(plastic / 5506.0, 1.0, 0.02);
  EXPECT_NEAR(b.pressure / 1.446e9, 1.0, 0.02);
  EXPECT_LT(std::abs(balance), 5e-3);  // the wall's work went into the rod
  // The plastic work: behind the plastic wave the axial strain is eps = v_HEL / c_e +
  // (100 m/s - v_HEL) / c_p (small strain, the exact wave speeds), of which the deviatoric part
  // beyond yield, a = 2/3 eps - Y / (3 G), is plastic; the work is Y a per volume over the
  // c_p t of rod the plastic wave has crossed. Within 5 %: the strain is 1.7 %, the finite-strain
  // terms are of that order, and the fronts are smeared over a few particles.
  const double Y = 0.26e9, G = 28.6e9, vHel = b.precursor;
  const double eps = vHel / 6520.0 + (100.0 - vHel) / 5506.0;
  const double plasticWork = Y * (2.0 / 3.0 * eps - Y / (3 * G)) * 5506.0 * 2.5e-6;
  std::printf("piston: plastic work %.4e J/m^2 (small-strain theory %.4e), viscous heating %.4e\n",
              solver.budgets().plasticWork, plasticWork, solver.budgets().viscousWork);
  EXPECT_NEAR(solver.budgets().plasticWork / plasticWork, 1.0, 0.05);
  EXPECT_LT(solver.budgets().plasticWork + solver.budgets().viscousWork, t.internal);
}

TEST(Walls, MovingStonewallDrivesTheElasticPlasticPiston) {
  checkPiston("");
}

// The same with the total-Lagrangian formulation, whose stonewall is a penalty plane
// (src/sph/total_lagrangian.cpp).
TEST(Walls, MovingStonewallDrivesTheTotalLagrangianPiston) {
  checkPiston("sph: {formulation: total-lagrangian}\n");
}

// A fixed (no-slip) plane: its images reflect the whole velocity, which no symmetric problem
// does, so the forces across it do net work. The balance closes when that work is counted. The
// axisymmetric copper Taylor bar at 0.5 mm, its stonewall made a fixed plane, 30 us; the
// solver's budgets are per radian, its totals full-body.
TEST(Walls, FixedPlaneWorkClosesTheEnergyBalance) {
  std::ifstream in(std::string(SHATTER_SOURCE_DIR) +
                   "/examples/taylor-bar-copper-axisymmetric.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string deck = ss.str();
  auto edit = [&](const std::string& from, const std::string& to) {
    const auto k = deck.find(from);
    ASSERT_NE(k, std::string::npos)
        << "taylor-bar-copper-axisymmetric.yaml no longer holds '" << from << "'";
    deck.replace(k, from.size(), to);
  };
  edit("end_time: 80 us", "end_time: 30 us");
  edit("resolution: 0.25 mm", "resolution: 0.5 mm");
  edit("{type: stonewall, plane: y = 0, name: anvil}", "{type: fixed, plane: y = 0, name: anvil}");
  auto solver = buildSolver<2>(test::deckFromText(deck));
  solver.initialise();
  const auto t0 = solver.totals();
  const double e0 = t0.kinetic + t0.internal;
  test::advanceTo(solver, 30e-6);
  const auto t = solver.totals();
  const double w = 2 * M_PI * solver.boundaryWork();
  std::printf("fixed plane: kinetic + internal changed by %.2f %%, the plane's work %.2f %%\n",
              100 * (t.kinetic + t.internal - e0) / e0, 100 * w / e0);
  EXPECT_GT(std::abs(w), 5e-3 * e0);  // not negligible: without it the balance misses
  EXPECT_LT(std::abs(t.kinetic + t.internal - w - e0) / e0, 5e-3);
}
