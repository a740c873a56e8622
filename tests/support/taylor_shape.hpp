// SPDX-License-Identifier: Apache-2.0
// The shape of an SPH Taylor bar at the end of its run.
#pragma once
#include <algorithm>
#include <utility>

#include "sph/particles.hpp"

namespace shatter::test {

// Final length (highest minus lowest particle centre + one spacing: a bar that rebounds from a
// stonewall is measured, not its height above the wall) and foot diameter (twice the largest
// distance from the axis of an intact particle centre (damage < 0.99) within one spacing of the
// lowest, + one spacing; failed particles that fly off are no part of the foot) of a Taylor bar
// whose axis is the last coordinate, m.
template <int Dim>
std::pair<double, double> taylorShape(const sph::Particles<Dim>& p, double dx) {
  double top = -1e30, bottom = 1e30, radius = 0;
  for (std::size_t i = 0; i < p.nReal; ++i) {
    top = std::max(top, p.x[i][Dim - 1]);
    bottom = std::min(bottom, p.x[i][Dim - 1]);
  }
  for (std::size_t i = 0; i < p.nReal; ++i)
    if (p.x[i][Dim - 1] < bottom + dx && p.state[i].damage < 0.99)
      radius = std::max(radius, p.x[i].template head<Dim - 1>().norm());
  return {top - bottom + dx, 2 * radius + dx};
}

}  // namespace shatter::test
