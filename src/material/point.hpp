// SPDX-License-Identifier: Apache-2.0
// The material-point interface shared by every solver (SPH particles, FEM integration points,
// FDEM triangles): given the rate of deformation over dt, the current density and the point's
// history, update the Cauchy stress. Tensors are always 3 x 3; a 1D or 2D solver embeds its
// velocity gradient (uniaxial strain / plane strain).
#pragma once
#include <array>

#include "core/types.hpp"
#include "material/history.hpp"
#include "material/parameters.hpp"

namespace shatter {

// Kinematics at one material point over one step.
struct PointKinematics {
  Mat3 D = Mat3::Zero();  // rate of deformation, sym(L), 1/s
  Mat3 W = Mat3::Zero();  // spin, skew(L), 1/s
  // Increment of the deformation gradient over the step, dF = dx_{n+1} / dx_n (F_{n+1} = dF F_n):
  // exact from the nodes of an element (FDEM triangles), I + dt L for a particle. No model uses
  // it yet; hyperelastic and total-Lagrangian models will.
  Mat3 dF = Mat3::Identity();
  double rho = 0;   // current density, kg/m^3
  double dt = 0;    // step, s
  double h = 0;     // cell size (particle spacing, element length), m
  double time = 0;  // time at the end of the step, s (programmed burn)
};

// History of one material point. The solver integrates the specific internal energy `e`
// (it owns the energy equation, including artificial-viscosity heating); the material
// update returns pressure and deviatoric stress consistent with it.
struct PointState {
  double e = 0;            // specific internal energy, J/kg
  Mat3 S = Mat3::Zero();   // deviatoric Cauchy stress, Pa
  double p = 0;            // pressure (positive in compression), Pa
  double eps_p = 0;        // equivalent plastic strain
  double damage = 0;       // 0 intact .. 1 fully failed
  double temperature = 0;  // K (0 when the material has no thermal model)
  // Model-specific history; which slot holds what is the material's HistoryLayout (history.hpp).
  std::array<double, kHistoryCapacity> history{};

  Mat3 sigma() const { return S - p * Mat3::Identity(); }
};

// Second invariant of a deviatoric tensor, J2 = S:S / 2.
inline double secondInvariant(const Mat3& S) {
  return 0.5 * S.squaredNorm();
}
// Von Mises equivalent stress, sqrt(3 J2).
inline double vonMises(const Mat3& S) {
  return std::sqrt(1.5 * S.squaredNorm());
}
inline Mat3 deviator(const Mat3& A) {
  return A - (A.trace() / 3.0) * Mat3::Identity();
}

}  // namespace shatter
