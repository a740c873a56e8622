// SPDX-License-Identifier: Apache-2.0
// A deck's shape (io/config.hpp, three components) as the geometry of a run of dimension Dim.
#pragma once
#include "geometry/shapes.hpp"
#include "io/config.hpp"

namespace shatter {

template <int Dim>
Shape<Dim> toShape(const ShapeSpec& spec) {
  if (const auto* b = std::get_if<BoxSpec>(&spec))
    return Box<Dim>{b->lo.head<Dim>(), b->hi.head<Dim>()};
  if (const auto* s = std::get_if<SphereSpec>(&spec))
    return Sphere<Dim>{s->center.head<Dim>(), s->radius, s->innerRadius};
  const auto& c = std::get<CylinderSpec>(spec);
  return Cylinder<Dim>{c.base.head<Dim>(), c.axis.head<Dim>().normalized(), c.radius, c.length};
}

}  // namespace shatter
