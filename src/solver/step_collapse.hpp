// SPDX-License-Identifier: Apache-2.0
// Time-step collapse: a run is unstable when its stable step falls by 10^4 from its value at
// the start (or at the last resume), or to a value that cannot advance the clock: zero, a
// subnormal, not finite, or so small beside t that t + dt == t. Each of these would otherwise
// step for ever without reaching the end time.
#pragma once
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace shatter {

// Throws InstabilityError when `next` (s) is not a normal positive double, fell below 10^-4 of
// `reference` (s), or does not advance `time` (s).
inline void checkStepCollapse(double next, double reference, double time) {
  const bool usable = std::isfinite(next) && std::isnormal(next) && next > 0;
  if (usable && next >= 1e-4 * reference && time + next > time) return;
  std::ostringstream msg;
  if (!std::isfinite(next))
    msg << "time step is not finite (" << next << " s) at t = " << time << " s";
  else if (usable && next >= 1e-4 * reference)
    msg << "time step " << next << " s is too small to advance the clock at t = " << time << " s";
  else
    msg << "time step collapsed from " << reference << " s to " << next << " s at t = " << time
        << " s";
  throw InstabilityError(msg.str());
}

}  // namespace shatter
