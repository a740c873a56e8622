// SPDX-License-Identifier: Apache-2.0
// Spall strength from a window-interface velocity trace (src/analysis/spall.hpp) on synthetic
// traces whose answer is known: seed 003 eq. (3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>

#include "analysis/spall.hpp"

using namespace shatter;

namespace {

// A piecewise-linear trace through the corners (t_k, v_k), sampled every dt (the corners fall on
// samples).
struct Trace {
  std::vector<double> time, speed;
};
Trace piecewiseLinear(const std::vector<std::pair<double, double>>& corners, double dt) {
  Trace out;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const auto [t0, v0] = corners[k];
    const auto [t1, v1] = corners[k + 1];
    const int n = static_cast<int>(std::lround((t1 - t0) / dt));
    for (int i = 0; i < n; ++i) {
      out.time.push_back(t0 + i * dt);
      out.speed.push_back(v0 + (v1 - v0) * i / n);
    }
  }
  out.time.push_back(corners.back().first);
  out.speed.push_back(corners.back().second);
  return out;
}

// Longitudinal impedances rho0 C_L of about the demo's pair, Westerly granite and PMMA, kg/(m^2 s).
constexpr double kZTarget = 2630.0 * 5420.0;
constexpr double kZWindow = 1186.0 * 2750.0;

}  // namespace

TEST(Spall, PullBackOfASyntheticTraceGivesSeed003Eq3) {
  // Rest until 3 us, rise to V_max = 82 m/s at 4 us, fall to the pull-back minimum
  // V_min = 50 m/s at 6 us, re-accelerate to 60 m/s at 7 us and ring down slowly.
  const double vMax = 82.0, tMax = 4e-6, vMin = 50.0, tMin = 6e-6;
  const Trace trace = piecewiseLinear(
      {{0.0, 0.0}, {3e-6, 0.0}, {tMax, vMax}, {tMin, vMin}, {7e-6, 60.0}, {12e-6, 55.0}}, 1e-9);
  const SpallResult r = spallFromInterfaceVelocity(trace.time, trace.speed, kZTarget, kZWindow);
  EXPECT_TRUE(r.pullBack);
  EXPECT_DOUBLE_EQ(r.vMax, vMax);
  EXPECT_NEAR(r.tMax, tMax, 1e-15);
  EXPECT_DOUBLE_EQ(r.vMin, vMin);
  EXPECT_NEAR(r.tMin, tMin, 1e-15);
  // Seed 003 eq. (3): sigma = (V_B - V_A)/2 Z_t, V_B = V_max (Z_t - Z_w)/Z_t,
  // V_A = V_min (Z_t + Z_w)/Z_t.
  const double vB = vMax * (kZTarget - kZWindow) / kZTarget;
  const double vA = vMin * (kZTarget + kZWindow) / kZTarget;
  const double expected = 0.5 * (vB - vA) * kZTarget;
  EXPECT_NEAR(r.strength / expected, 1.0, 1e-12);
  std::printf("synthetic pull-back: spall strength %.3f MPa\n", r.strength * 1e-6);
}

TEST(Spall, NoPullBackWithoutADrop) {
  // Rise to 82 m/s and hold: no drop, no minimum.
  const Trace plateau = piecewiseLinear({{0.0, 0.0}, {1e-6, 82.0}, {10e-6, 82.0}}, 1e-9);
  EXPECT_FALSE(
      spallFromInterfaceVelocity(plateau.time, plateau.speed, kZTarget, kZWindow).pullBack);
  // Rise, fall by 40 % too late for a plateau as long as the fall to be recorded: no pull-back.
  const Trace late = piecewiseLinear({{0.0, 0.0}, {1e-6, 82.0}, {8e-6, 82.0}, {10e-6, 49.0}}, 1e-9);
  EXPECT_FALSE(spallFromInterfaceVelocity(late.time, late.speed, kZTarget, kZWindow).pullBack);
}

TEST(Spall, APlateauAfterTheFallIsThePullBack) {
  // Behind a window: rise to 82 m/s, fall to 50 m/s between 5 and 6 us, hold until 9 us, then
  // fall again to 30 m/s (the spalled layer rings). V_min is the plateau's 50 m/s at 6 us, not
  // the later, lower speed.
  const Trace t = piecewiseLinear({{0.0, 0.0},
                                   {3e-6, 0.0},
                                   {4e-6, 82.0},
                                   {5e-6, 82.0},
                                   {6e-6, 50.0},
                                   {9e-6, 50.0},
                                   {10e-6, 30.0},
                                   {12e-6, 30.0}},
                                  1e-9);
  const SpallResult r = spallFromInterfaceVelocity(t.time, t.speed, kZTarget, kZWindow);
  EXPECT_TRUE(r.pullBack);
  EXPECT_DOUBLE_EQ(r.vMin, 50.0);
  EXPECT_NEAR(r.tMin, 6e-6, 1e-15);
}

TEST(Spall, RejectsAnEmptyOrMismatchedTrace) {
  EXPECT_THROW(spallFromInterfaceVelocity({}, {}, kZTarget, kZWindow), std::invalid_argument);
  EXPECT_THROW(spallFromInterfaceVelocity({0.0, 1.0}, {0.0}, kZTarget, kZWindow),
               std::invalid_argument);
}
