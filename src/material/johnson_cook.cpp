// SPDX-License-Identifier: Apache-2.0
#include "material/johnson_cook.hpp"

#include "material/strength.hpp"

namespace shatter {

void JohnsonCookStrength::update(const PointKinematics& k, PointState& s,
                                 const HistoryLayout&) const {
  s.S = jaumannTrial(s.S, k, G);
  if (s.temperature == 0) s.temperature = Troom;  // a point that never saw a temperature
  const double rate = equivalentStrainRate(k.D);
  const double q = vonMises(s.S);
  // The rate and thermal factors once per call. Below (A x rate) x thermal, which rounds to at
  // most the flow stress y0 (hardening >= A for B >= 0), the point is elastic without the power
  // eps_p^n.
  const double rf = rateFactor(rate), tf = thermalFactor(s.temperature);
  if (tableSize == 0 && q <= (A * rf) * tf) return;
  // A point that has flowed before: y0 = (A + B eps_p^n) x rate x thermal and its slope
  // d y0 / d eps_p from the one power eps_p^(n-1).
  const bool flowed = tableSize == 0 && s.eps_p > 1e-12;
  double y0, slope0 = 0;
  if (flowed) {
    const double p = std::pow(s.eps_p, n - 1);
    y0 = ((A + B * (p * s.eps_p)) * rf) * tf;
    slope0 = B * n * p * (rf * tf);
  } else {
    y0 = (hardening(s.eps_p) * rf) * tf;
  }
  if (y0 <= 0) {  // molten
    s.S.setZero();
    return;
  }
  if (q <= y0) return;
  // Radial return with hardening: solve g(dl) = q - 3 G dl - sigma_y(eps_p + dl) = 0 for dl by
  // bisection-safeguarded Newton on [0, (q - y0) / 3G] (g changes sign there). The rate and
  // thermal factors hold through the return; eps^n and its slope n eps^(n-1) come from one
  // power. For n <= 1 (every preset) sigma_y is concave in eps_p, so g is convex, and Newton
  // iterates that start where g > 0 rise monotonically onto the root; the bracket keeps any other
  // n safe. A point that has flowed starts at the root of the tangent at dl = 0, which costs
  // nothing more. One yielding for the first time, where the slope of eps^n is infinite, starts
  // at the perfectly plastic bound (q - y0) / 3G, from which the first step lands below the root.
  const double factor = rf * tf;
  auto yield = [&](double eps, double& slope) {
    if (tableSize > 0 || !(eps > 1e-12)) {
      slope = hardeningSlope(eps) * factor;
      return hardening(eps) * factor;
    }
    const double p = std::pow(eps, n - 1);
    slope = B * n * p * factor;
    return (A + B * (p * eps)) * factor;
  };
  double lo = 0, hi = (q - y0) / (3 * G);
  double dl = flowed ? std::min(hi, (q - y0) / (3 * G + slope0)) : hi;
  for (int it = 0; it < 60; ++it) {
    const double eps = s.eps_p + dl;
    double slope;
    const double g = q - 3 * G * dl - yield(eps, slope);
    if (g > 0)
      lo = dl;
    else
      hi = dl;
    double next = dl + g / (3 * G + slope);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - dl) <= 1e-14 * std::max(1e-3, s.eps_p)) {
      dl = next;
      break;
    }
    dl = next;
  }
  const double y = q - 3 * G * dl;
  s.S *= y / q;
  s.eps_p += dl;
  if (cp > 0 && beta > 0) s.temperature += beta * y * dl / (rho0 * cp);
}

static_assert(StrengthModel<JohnsonCookStrength>);

}  // namespace shatter
