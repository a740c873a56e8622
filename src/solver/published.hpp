// SPDX-License-Identifier: Apache-2.0
// What a solver publishes to the rest of a run: named fields over its points or cells, the
// cells themselves (type and connectivity), and a point view (position, velocity, mass,
// density, smoothing size, body, global id). Writers, gauges, checkpoints and analysis read
// only these views, never a solver's own store. Views are strided spans over the solver's
// arrays, so publishing copies nothing: they stay valid until the solver next changes its
// arrays (a step, a sort).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace shatter {

// A read-only strided array: item i, component c is data[i * stride + c].
template <class T>
struct Strided {
  const T* data = nullptr;
  std::size_t stride = 1;  // elements of T between consecutive items
  T operator()(std::size_t i, int c = 0) const { return data[i * stride + c]; }
  bool empty() const { return data == nullptr; }
};

// One published field. `name` is the deck's name (`pressure`), `unit` the suffix of the
// written array (`Pa` gives `pressure_Pa`; empty for a dimensionless field). `components` is
// what a writer writes per item (3 for a vector, 9 for a tensor, padded with zeros), `stored`
// how many the view holds per item (Dim for a vector of a 2D run).
struct FieldView {
  std::string name, unit;
  int components = 1, stored = 1;
  bool onCells = false;  // defined on cells instead of points
  Strided<double> real;
  Strided<std::int32_t> integer;  // set instead of `real` for integer fields
  double operator()(std::size_t i, int c) const {
    if (c >= stored) return 0.0;
    return integer.empty() ? real(i, c) : static_cast<double>(integer(i, c));
  }
  std::string arrayName() const { return unit.empty() ? name : name + "_" + unit; }
};

// Cells of a mesh in VTK's convention: connectivity into the points, the end offset of each
// cell, and the VTK cell type (5 triangle, 9 quad, 10 tetrahedron, 12 hexahedron, 3 line).
// Empty for a particle solver: its points are written as vertices.
struct CellView {
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  std::size_t size() const { return types.size(); }
};

// The points of a solver for gauges and analysis. `h` is the smoothing length of a particle or
// the size of a node's cells: the reach over which a gauge averages.
template <int Dim>
struct PointView {
  std::size_t count = 0;
  Strided<double> x, v;              // Dim components each
  Strided<double> m, rho, h;         // kg (per metre or per m^2 in 2D, 1D), kg/m^3, m
  Strided<double> cellSize;          // initial spacing of a particle, size of an element, m
  Strided<double> damage;            // 0 intact .. 1 failed
  Strided<std::int32_t> body;        // index into the deck's bodies
  const std::int64_t* id = nullptr;  // global id, unique across solvers

  Vec<Dim> position(std::size_t i) const {
    Vec<Dim> r;
    for (int d = 0; d < Dim; ++d) r[d] = x(i, d);
    return r;
  }
  Vec<Dim> velocity(std::size_t i) const {
    Vec<Dim> r;
    for (int d = 0; d < Dim; ++d) r[d] = v(i, d);
    return r;
  }
  double volume(std::size_t i) const { return m(i) / rho(i); }
};

// The motion of a solver's points as a contact stage changes it: positions and velocities at the
// start of the kick, masses, and the accelerations the kick will apply (writable).
template <int Dim>
struct MotionView {
  std::size_t count = 0;
  const double* x = nullptr;  // Dim per point
  const double* v = nullptr;  // Dim per point
  const double* m = nullptr;
  double* a = nullptr;  // Dim per point
};

// The contact surface of a meshed solver, as a contact stage between solvers sees it: facets
// (3D: triangles, each exposed quadrilateral split in two; 2D: segments) of the points of its
// points(), ordered so that (b - a) x (c - a) (3D) or perp(b - a) (2D) points out of the body.
// Facets lying on a symmetry plane of the run are left out: nothing meets a body there.
template <int Dim>
struct SurfaceView {
  const std::array<int, Dim>* facet = nullptr;
  std::size_t count = 0;
};

}  // namespace shatter
