// SPDX-License-Identifier: Apache-2.0
// Test helper: the speed of a compression front in a bar moving at -v0 along `axis` (x by
// default) onto a held plane or wall at 0, from the half-amplitude crossing times (the mean
// velocity along the axis of the nodes within `near` of each probe passing -v0 / 2, interpolated
// within the step) at two probes; their difference removes the start-up. Works for any solver with
// positions(), velocities(), nodeCount() and the drift / evaluate / kick phases.
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

namespace shatter::test {

template <class Solver>
double frontSpeed(Solver& s, const double (&probes)[2], double near, double v0, double tMax,
                  int axis = 0) {
  std::vector<std::size_t> nodes[2];
  for (int k = 0; k < 2; ++k)
    for (std::size_t n = 0; n < s.nodeCount(); ++n)
      if (std::abs(s.positions()[n][axis] - probes[k]) < near) nodes[k].push_back(n);
  double crossing[2] = {0, 0}, previous[2] = {-v0, -v0};
  double t = 0;
  while (crossing[1] == 0 && t < tMax) {
    const double tPrev = t, dt = s.stableStep();
    s.drift(dt);
    s.evaluate(t + dt, dt);
    s.kick(t + dt, dt);
    t += dt;
    for (int k = 0; k < 2; ++k) {
      double v = 0;
      for (const auto n : nodes[k]) v += s.velocities()[n][axis];
      v /= static_cast<double>(nodes[k].size());
      if (crossing[k] == 0 && v > -0.5 * v0)
        crossing[k] = tPrev + (t - tPrev) * (-0.5 * v0 - previous[k]) / (v - previous[k]);
      previous[k] = v;
    }
  }
  return (probes[1] - probes[0]) / (crossing[1] - crossing[0]);
}

}  // namespace shatter::test
