// SPDX-License-Identifier: Apache-2.0
// Shapes that bodies are made of, and the cubic particle lattice that fills them.
#pragma once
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
// width 2 radius, in 1D an interval).
template <int Dim>
struct Cylinder {
  Vec<Dim> base, axis;
  double radius = 0, length = 0;
  bool contains(const Vec<Dim>& p) const {
    const Vec<Dim> d = p - base;
    const double s = d.dot(axis);
    if (s < 0 || s >= length) return false;
    return (d - s * axis).norm() < radius;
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
  double cellVolume = 0;  // volume per particle (m^Dim)
  double spacing = 0;     // mean spacing, cellVolume^(1/Dim)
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

template <int Dim>
Lattice<Dim> fillLattice(const Shape<Dim>& shape, double dx) {
  return fillLattice<Dim>(shape, dx, std::visit([](const auto& s) { return s.lower(); }, shape),
                          std::visit([](const auto& s) { return s.upper(); }, shape));
}

}  // namespace shatter
