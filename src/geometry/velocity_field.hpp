// SPDX-License-Identifier: Apache-2.0
// A body's initial velocity: a uniform part plus a radial part of given speed, directed away
// from a centre (1D, 2D), from an axis through a centre (3D), or along r (axisymmetric). The
// radial part is the expanding-ring and expanding-cylinder benchmarks' loading (Grady & Benson
// 1983, Exp. Mech. 23; Zhou, Molinari & Ramesh 2006, Int. J. Impact Eng. 33): a thin ring of
// radius R moving out at v has the hoop strain rate v / R.
#pragma once
#include "core/types.hpp"

namespace shatter {

// The deck's `radial_velocity:` (three components whatever the run's dimension).
struct RadialVelocitySpec {
  double speed = 0;  // m/s, outward
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // 3D: unit axis through the centre
};

template <int Dim>
struct VelocityField {
  Vec<Dim> uniform = Vec<Dim>::Zero();
  double radial = 0;
  Vec<Dim> center = Vec<Dim>::Zero();
  Vec<Dim> axis = Vec<Dim>::Zero();  // 3D only
  bool axisymmetric = false;         // 2D (r, z): radial is along r

  VelocityField() = default;
  // A uniform velocity (any Eigen expression of one) converts.
  template <class Derived>
  VelocityField(const Eigen::MatrixBase<Derived>& u) : uniform(u) {}  // NOLINT
  VelocityField(const Vec3& u, const RadialVelocitySpec& spec, bool axisym)
      : uniform(u.head<Dim>()),
        radial(spec.speed),
        center(spec.center.head<Dim>()),
        axis(spec.axis.head<Dim>()),
        axisymmetric(axisym) {}

  // The velocity at x. A point on the centre (or the axis) has no radial direction: only the
  // uniform part.
  Vec<Dim> at(const Vec<Dim>& x) const {
    if (radial == 0) return uniform;
    Vec<Dim> d = Vec<Dim>::Zero();
    if (axisymmetric) {
      d[0] = 1.0;
    } else {
      d = x - center;
      if constexpr (Dim == 3) d -= d.dot(axis) * axis;
      const double n = d.norm();
      if (!(n > 0)) return uniform;
      d /= n;
    }
    return uniform + radial * d;
  }
};

}  // namespace shatter
