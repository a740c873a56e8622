// SPDX-License-Identifier: Apache-2.0
// Coulomb friction and normal damping of a penalty contact, shared by the contacts that press a
// point onto a facet (FEM node to surface, the particle-surface stage): the tangential force
// opposes the point's sliding over the facet with the magnitude mu f_n (Coulomb's law in the
// regularised form of penalty contact: Wriggers 2006, Computational Contact Mechanics, 2nd ed.,
// sect. 5.2), no more than stops that sliding within the step (sticking), so that friction never
// reverses it.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace shatter {

template <int Dim>
struct FrictionForce {
  Vec<Dim> force = Vec<Dim>::Zero();  // on the point; the facet's nodes take -w_j of it, N
  double power = 0;                   // the rate at which it dissipates work, W
};

// `rel`: the point's velocity less the facet's at the contact point (sum_j w_j v_j); `normal`:
// the facet's unit normal; `limit`: the Coulomb bound mu f_n, N; `compliance`: the change of the
// sliding speed per unit impulse, 1 / m_point + sum_j w_j^2 / m_j (1/kg). A force f on the point
// and -w_j f on the nodes change the sliding speed by dt f compliance; dt = 0 leaves it unbounded.
template <int Dim>
FrictionForce<Dim> coulombFriction(const Vec<Dim>& rel, const Vec<Dim>& normal, double limit,
                                   double dt, double compliance) {
  const Vec<Dim> slide = rel - rel.dot(normal) * normal;
  const double speed = slide.norm();
  if (!(speed > 0)) return {};
  double ft = limit;
  if (dt > 0) ft = std::min(ft, speed / (dt * compliance));
  return {-(ft / speed) * slide, ft * speed};
}

// A dashpot along a penalty contact's normal, a fraction `zeta` of the critical damping of the
// spring `k` between the point and the facet, c = 2 zeta sqrt(k m), m = 1 / compliance (the
// two-mass oscillator's reduced mass), as the viscous contact damping of explicit codes (LS-DYNA
// Keyword User's Manual, *CONTACT, card 2 VDC: a percentage of critical; Belytschko & Neal 1991,
// Int. J. Numer. Meth. Eng. 31, 547-572). It takes out the ringing of a stiff spring under a
// point that arrives fast (a detonation product particle on a casing), which a continuum
// does not have. `spring`: the spring's force k depth (N, >= 0); `approach`: the point's
// velocity towards the facet, -(rel . normal) (m/s). The normal force spring + c approach never
// pulls (floored at 0); `power` is the rate at which the dashpot dissipates work (>= 0).
struct NormalDamping {
  double force = 0;  // the whole normal force, spring and dashpot, N
  double power = 0;  // W
};
inline NormalDamping dampedNormal(double spring, double approach, double k, double compliance,
                                  double zeta) {
  if (!(zeta > 0)) return {spring, 0.0};
  const double c = 2 * zeta * std::sqrt(k / compliance);
  const double force = std::max(0.0, spring + c * approach);
  return {force, (force - spring) * approach};
}

// The central-difference step of a damped spring relative to the undamped one,
// sqrt(1 + zeta^2) - zeta (Belytschko, Liu & Moran 2000, Nonlinear Finite Elements for Continua
// and Structures, eq. 6.2.13); exactly 1 without damping.
inline double dampedStepFactor(double zeta) {
  return zeta > 0 ? std::sqrt(1 + zeta * zeta) - zeta : 1.0;
}

}  // namespace shatter
