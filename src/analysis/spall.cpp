// SPDX-License-Identifier: Apache-2.0
#include "analysis/spall.hpp"

#include <cmath>
#include <stdexcept>

namespace shatter {

double longitudinalImpedance(double rho0, double K, double G) {
  return rho0 * std::sqrt((K + 4.0 * G / 3.0) / rho0);
}

SpallResult spallFromInterfaceVelocity(const std::vector<double>& time,
                                       const std::vector<double>& speed, double zTarget,
                                       double zWindow, double riseFraction, double dropFraction) {
  if (time.size() != speed.size() || time.empty())
    throw std::invalid_argument("spall analysis needs a non-empty velocity history");
  SpallResult r;
  std::size_t iMax = 0;
  for (std::size_t i = 0; i < speed.size(); ++i)
    if (speed[i] > speed[iMax]) iMax = i;
  r.vMax = speed[iMax], r.tMax = time[iMax];
  // The pull-back minimum: once the speed has fallen below (1 - dropFraction) of the peak, the
  // lowest speed before it rises again by more than riseFraction of the peak, or where the fall
  // ends on a plateau: the first minimum after which the speed stays within riseFraction of the
  // peak for as long as it took to fall there from 95 % of the peak; V_min is then the
  // plateau's lowest speed. (Behind a window the interface often settles on a plateau after the
  // pull-back and falls again later, when the spalled layer rings.)
  std::size_t iMin = iMax, iFall = iMax;  // iFall: the last point at 95 % of the peak or above
  bool dropped = false;
  for (std::size_t i = iMax; i < speed.size(); ++i) {
    if (!dropped && speed[i] >= (1.0 - 0.5 * dropFraction) * r.vMax) iFall = i;
    dropped = dropped || speed[i] < (1.0 - dropFraction) * r.vMax;
    if (speed[i] < speed[iMin]) iMin = i;
    if (dropped && speed[i] - speed[iMin] > riseFraction * r.vMax) {
      r.pullBack = true;
      break;
    }
    if (dropped && i == iMin) {
      const double until = time[i] + (time[i] - time[iFall]);
      if (until > time.back()) continue;
      double highest = speed[i];
      std::size_t lowest = i;
      for (std::size_t k = i; k < speed.size() && time[k] <= until; ++k) {
        highest = std::max(highest, speed[k]);
        if (speed[k] < speed[lowest]) lowest = k;
      }
      if (highest - speed[lowest] < riseFraction * r.vMax) {
        iMin = lowest;  // the lowest speed of the plateau
        r.pullBack = true;
        break;
      }
    }
  }
  r.vMin = speed[iMin], r.tMin = time[iMin];
  const double vB = r.vMax * (zTarget - zWindow) / zTarget;
  const double vA = r.vMin * (zTarget + zWindow) / zTarget;
  r.strength = 0.5 * (vB - vA) * zTarget;
  return r;
}

}  // namespace shatter
