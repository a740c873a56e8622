// SPDX-License-Identifier: Apache-2.0
// Finite-element meshes (the FEM solver's, built here from the deck's shapes). Hexahedra (3D):
// structured boxes, cylinders meshed as an O-grid (an inner square block and four blocks blended
// out to the circle, so no element degenerates on the axis) and spheres meshed the same way in 3D
// (an inner cube blended out to the sphere). Nodes of a hexahedron follow VTK's order (type 12):
// 0-3 counter-clockwise on the face zeta = -1 seen from +zeta, 4-7 above them. Quadrilaterals (2D,
// VTK type 9, counter-clockwise): structured rectangles (boxes, and cylinders, which are rectangles
// in 2D) and discs as the same O-grid. Tubes and rings: structured in (r, theta, z).
#pragma once
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace shatter {

template <int Dim>
struct FeMesh {
  std::vector<Vec<Dim>> nodes;
  std::vector<std::array<int, Dim == 3 ? 8 : 4>> elements;
  // Simplices after them: four-node tetrahedra (3D), three-node triangles (2D), counted
  // counter-clockwise / with positive volume (simplexMeasure below).
  std::vector<std::array<int, Dim + 1>> simplices;
  std::size_t size() const { return elements.size() + simplices.size(); }
};
using HexMesh = FeMesh<3>;
using QuadMesh = FeMesh<2>;

// The signed volume (3D) or area (2D) of a simplex: (x1 - x0) . ((x2 - x0) x (x3 - x0)) / 6, or
// ((x1 - x0) x (x2 - x0)) / 2; positive for the orientation the meshes keep (as the FEM solver's
// tet4 and tri3 elements compute it).
inline double simplexMeasure(const Vec3* x) {
  const Vec3 d1 = x[1] - x[0], d2 = x[2] - x[0], d3 = x[3] - x[0];
  return d1.dot(d2.cross(d3) / 6.0);
}
inline double simplexMeasure(const Vec2* x) {
  const Vec2 d1 = x[1] - x[0], d2 = x[2] - x[0];
  return 0.5 * (d1.x() * d2.y() - d1.y() * d2.x());
}

// A box of ceil(extent / size) elements per side (at least one).
HexMesh boxMesh(const Vec3& lo, const Vec3& hi, double size);
// A cylinder from `base` along unit `axis`, of `radius` and `length`: an O-grid of 2m x 2m
// elements across (m = ceil(radius / size)), ceil(length / size) along. The grid lines of the
// cross-section include the two planes through the axis normal to the global axes, so a
// symmetry plane through the axis cuts along element faces.
HexMesh cylinderMesh(const Vec3& base, const Vec3& axis, double radius, double length, double size);
// A tube from `base` along unit `axis` between `innerRadius` and `radius`: ceil(wall / size)
// elements through the wall, ceil(length / size) along, and around it the multiple of 4 nearest
// above 2 pi r_mean / size, the first row of elements starting on the plane of the axis and
// cylinderMesh's e1 (so a symmetry plane through the axis normal to a global axis cuts along
// element faces).
HexMesh tubeMesh(const Vec3& base, const Vec3& axis, double innerRadius, double radius,
                 double length, double size);
// A sphere of `radius` about `center`: 2m x 2m x 2m elements (m = ceil(radius / size)), an inner
// cube blended out to the sphere along the rays from the centre (no element degenerates at the
// centre or the surface); the three planes through the centre normal to the axes are grid
// planes.
HexMesh sphereMesh(const Vec3& center, double radius, double size);
// A rectangle of ceil(extent / size) elements per side.
QuadMesh rectangleMesh(const Vec2& lo, const Vec2& hi, double size);
// A rectangle from `base` along unit `axis`, `length` long and 2 `halfWidth` wide (a cylinder's
// section in 2D).
QuadMesh stripMesh(const Vec2& base, const Vec2& axis, double halfWidth, double length,
                   double size);
// A disc of `radius` about `center`: the O-grid of cylinderMesh's cross-section, 2m x 2m elements.
QuadMesh discMesh(const Vec2& center, double radius, double size);
// A ring between `innerRadius` and `radius` about `center`: tubeMesh's cross-section (its grid
// lines include the two axes through the centre).
QuadMesh annulusMesh(const Vec2& center, double innerRadius, double radius, double size);
// Keeps the elements whose centroid lies on side `side` (+1 above, -1 below) of the plane
// x_axis = position, and drops the nodes no element uses; throws InputError naming `what` when
// a kept element reaches across the plane (the plane cuts elements instead of running along
// their faces).
template <int Dim>
void clipMesh(FeMesh<Dim>& mesh, int axis, double position, int side, double size,
              const std::string& what, const SourceLocation& where);
// Refuses (InputError naming `what`, the element and its position) an element whose Jacobian
// is not positive at each of its corners: inverted, degenerate or badly numbered.
template <int Dim>
void checkMesh(const FeMesh<Dim>& mesh, const std::string& what, const SourceLocation& where);
// shatter::localityOrder (mesh/locality.hpp) on the elements, then the simplices: an
// unstructured mesh, which Gmsh numbers with little regard for where elements lie, then has
// neighbouring elements and nodes near each other in memory, and each thread's contiguous range
// of elements touches mostly its own range of nodes. (The meshes' nodes all belong to elements.)
template <int Dim>
void localityOrder(FeMesh<Dim>& mesh, double cell);
inline void checkHexMesh(const HexMesh& mesh, const std::string& what,
                         const SourceLocation& where) {
  checkMesh<3>(mesh, what, where);
}

}  // namespace shatter
