// SPDX-License-Identifier: Apache-2.0
// Test helper: steps a solver to `endTime` and returns the worst relative errors of its total
// energy (kinetic + internal, against the initial) and of its momentum (against the initial
// sum of |m v|) over the steps, from its totals().
#pragma once
#include <algorithm>
#include <cmath>
#include <utility>

namespace shatter::test {

template <class Solver>
std::pair<double, double> worstEnergyAndMomentumErrors(Solver& solver, double endTime) {
  const auto t0 = solver.totals();
  const double e0 = t0.kinetic + t0.internal;
  double worstEnergy = 0, worstMomentum = 0;
  while (solver.time() < endTime) {
    solver.step();
    const auto t = solver.totals();
    worstEnergy = std::max(worstEnergy, std::abs(t.kinetic + t.internal - e0) / e0);
    worstMomentum = std::max(worstMomentum, (t.momentum - t0.momentum).norm() / t0.momentumScale);
  }
  return {worstEnergy, worstMomentum};
}

}  // namespace shatter::test
