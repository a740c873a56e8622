// SPDX-License-Identifier: Apache-2.0
// Shapes that bodies are made of, and the cubic particle lattice that fills them.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "core/types.hpp"

namespace shatter {

template <int Dim>
struct Box {
  Vec<Dim> lo, hi;
  bool contains(const Vec<Dim>& p) const {
    return (p.array() >= lo.array()).all() && (p.array() < hi.array()).all();
  }
  Vec<Dim> lower() const { return lo; }
  Vec<Dim> upper() const { return hi; }
};

// A ball (interval in 1D, disc in 2D), hollow inside innerRadius (a shell, or a ring in 2D).
template <int Dim>
struct Sphere {
  Vec<Dim> center;
  double radius = 0;
  double innerRadius = 0;
  bool contains(const Vec<Dim>& p) const {
    const double r = (p - center).norm();
    return r < radius && r >= innerRadius;
  }
  Vec<Dim> lower() const { return center.array() - radius; }
  Vec<Dim> upper() const { return center.array() + radius; }
};

// A right circular cylinder from `base` along the unit axis `axis` (3D; in 2D a rectangle of
// width 2 radius, in 1D an interval); innerRadius > 0 makes it a tube (3D only: the deck
// refuses it in fewer dimensions).
template <int Dim>
struct Cylinder {
  Vec<Dim> base, axis;
  double radius = 0, length = 0;
  double innerRadius = 0;
  bool contains(const Vec<Dim>& p) const {
    const Vec<Dim> d = p - base;
    const double s = d.dot(axis);
    if (s < 0 || s >= length) return false;
    const double r = (d - s * axis).norm();
    return r < radius && r >= innerRadius;
  }
  Vec<Dim> lower() const {
    const Vec<Dim> e = (Vec<Dim>::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt() * radius;
    return base.cwiseMin(base + length * axis) - e;
  }
  Vec<Dim> upper() const {
    const Vec<Dim> e = (Vec<Dim>::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt() * radius;
    return base.cwiseMax(base + length * axis) + e;
  }
};

template <int Dim>
using Shape = std::variant<Box<Dim>, Sphere<Dim>, Cylinder<Dim>>;

// Cell-centred cubic lattice of spacing dx over the shape's bounding box, keeping the points
// inside the shape. For a box whose sides are multiples of dx the particles tile it exactly.
template <int Dim>
struct Lattice {
  std::vector<Vec<Dim>> points;
  double cellVolume = 0;        // volume per particle (m^Dim)
  double spacing = 0;           // mean spacing, cellVolume^(1/Dim)
  std::vector<double> volumes;  // each point's own cell (a polar lattice); empty: cellVolume
};

// The lattice over the box [lo, hi] (a part of the bounding box: a body clipped by symmetry
// planes is filled from the planes, so that its points lie half a cell from them).
template <int Dim>
Lattice<Dim> fillLattice(const Shape<Dim>& shape, double dx, const Vec<Dim>& lo,
                         const Vec<Dim>& hi) {
  Eigen::Matrix<long, Dim, 1> n;
  for (int d = 0; d < Dim; ++d) n[d] = std::max(1L, std::lround((hi[d] - lo[d]) / dx));
  Lattice<Dim> out;
  out.cellVolume = 1.0;
  for (int d = 0; d < Dim; ++d) out.cellVolume *= (hi[d] - lo[d]) / static_cast<double>(n[d]);
  out.spacing = std::pow(out.cellVolume, 1.0 / Dim);
  Eigen::Matrix<long, Dim, 1> k = Eigen::Matrix<long, Dim, 1>::Zero();
  for (;;) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d)
      p[d] =
          lo[d] + (static_cast<double>(k[d]) + 0.5) * (hi[d] - lo[d]) / static_cast<double>(n[d]);
    if (std::visit([&](const auto& s) { return s.contains(p); }, shape)) out.points.push_back(p);
    int d = 0;
    while (d < Dim && ++k[d] >= n[d]) k[d] = 0, ++d;
    if (d == Dim) break;
  }
  return out;
}

// How a particle body is filled: the cubic lattice above, or rings about a disc's centre (2D) or
// a cylinder's axis (3D, rings in layers along the axis), so that the body's curved surface is
// a row of particles rather than a lattice's staircase.
enum class LatticeKind { Cubic, Polar };

// The polar lattice of a 2D disc or ring (Sphere<2>) or a 3D cylinder or tube (Cylinder<3>):
// nr = round(wall / dx) rings at r_i = r_in + (i + 1/2) w (w = wall / nr), each of
// n_i = 4 round(2 pi r_i / 4 dx) points at angles (j + 1/2) 2 pi / n_i from the axis e1 of
// geometry (cylinderMesh's), in 3D in nz = round(length / dx) layers at (k + 1/2) length / nz.
// Each point's cell is its ring's area 2 pi r_i w / n_i (times length / nz): the cells sum to
// the shape's exact area (volume). The points are mirror-symmetric about the planes through the
// centre (axis) along and normal to e1 and e2, and none lies on them. `volumes` holds each
// point's cell; `spacing` is dx.
template <int Dim>
Lattice<Dim> polarLattice(const Shape<Dim>& shape, double dx) {
  Lattice<Dim> out;
  out.spacing = dx;
  if constexpr (Dim >= 2) {
    Vec<Dim> centre, e1 = Vec<Dim>::Zero(), e2 = Vec<Dim>::Zero(), e3 = Vec<Dim>::Zero();
    double inner = 0, outer = 0, length = 0;
    int layers = 1;
    if constexpr (Dim == 2) {
      const auto& s = std::get<Sphere<2>>(shape);
      centre = s.center, inner = s.innerRadius, outer = s.radius;
      e1 = Vec<2>(1, 0), e2 = Vec<2>(0, 1);
    } else {
      const auto& c = std::get<Cylinder<3>>(shape);
      centre = c.base, inner = c.innerRadius, outer = c.radius, length = c.length;
      e3 = c.axis.normalized();
      int ref = 0;  // e1 along the global axis most nearly normal to the axis, as cylinderMesh
      for (int d = 1; d < 3; ++d)
        if (std::abs(e3[d]) < std::abs(e3[ref])) ref = d;
      e1 = Vec<3>::Unit(ref) - e3[ref] * e3;
      e1.normalize();
      e2 = e3.cross(e1);
      layers = std::max(1, static_cast<int>(std::lround(length / dx)));
    }
    const int rings = std::max(1, static_cast<int>(std::lround((outer - inner) / dx)));
    const double w = (outer - inner) / rings, pi = std::acos(-1.0);
    out.cellVolume = 0;
    for (int k = 0; k < layers; ++k)
      for (int i = 0; i < rings; ++i) {
        const double r = inner + (i + 0.5) * w;
        const int n = 4 * std::max(1, static_cast<int>(std::lround(2 * pi * r / (4 * dx))));
        double cell = 2 * pi * r * w / n;
        if constexpr (Dim == 3) cell *= length / layers;
        for (int j = 0; j < n; ++j) {
          const double phi = (j + 0.5) * 2 * pi / n;
          Vec<Dim> x = centre + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
          if constexpr (Dim == 3) x += (k + 0.5) * length / layers * e3;
          out.points.push_back(x);
          out.volumes.push_back(cell);
        }
      }
    for (const double v : out.volumes) out.cellVolume += v / out.volumes.size();
  }
  return out;
}

template <int Dim>
Lattice<Dim> fillLattice(const Shape<Dim>& shape, double dx) {
  return fillLattice<Dim>(shape, dx, std::visit([](const auto& s) { return s.lower(); }, shape),
                          std::visit([](const auto& s) { return s.upper(); }, shape));
}

}  // namespace shatter
