// SPDX-License-Identifier: Apache-2.0
// The shapes a deck names (`box:`, `sphere:`, `cylinder:`), stored with three components
// whatever the run's dimension, and their geometry in a run of dimension Dim (shapes.hpp).
#pragma once
#include <variant>

#include "core/types.hpp"
#include "geometry/shapes.hpp"

namespace shatter {

struct BoxSpec {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};
struct SphereSpec {
  Vec3 center = Vec3::Zero();
  double radius = 0;
  double innerRadius = 0;  // > 0: a hollow shell (a ring in 2D)
};
struct CylinderSpec {
  Vec3 base = Vec3::Zero(), axis = Vec3::UnitZ();
  double radius = 0, length = 0;
  double innerRadius = 0;  // > 0: a tube (3D)
};
using ShapeSpec = std::variant<BoxSpec, SphereSpec, CylinderSpec>;

// A shape spec as the geometry of a run of dimension Dim (its first Dim components).
template <int Dim>
Shape<Dim> toShape(const ShapeSpec& spec) {
  if (const auto* b = std::get_if<BoxSpec>(&spec))
    return Box<Dim>{b->lo.head<Dim>(), b->hi.head<Dim>()};
  if (const auto* s = std::get_if<SphereSpec>(&spec))
    return Sphere<Dim>{s->center.head<Dim>(), s->radius, s->innerRadius};
  const auto& c = std::get<CylinderSpec>(spec);
  return Cylinder<Dim>{c.base.head<Dim>(), c.axis.head<Dim>().normalized(), c.radius, c.length,
                       c.innerRadius};
}

}  // namespace shatter
