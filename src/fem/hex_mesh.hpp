// SPDX-License-Identifier: Apache-2.0
// Hexahedral meshes for the FEM solver: structured boxes, cylinders meshed as an O-grid (an
// inner square block and four blocks blended out to the circle, so no element degenerates on
// the axis) and spheres meshed the same way in 3D (an inner cube blended out to the sphere). Nodes
// of a hexahedron follow VTK's order (type 12): 0-3 counter-clockwise on the face zeta = -1 seen
// from +zeta, 4-7 above them.
#pragma once
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace shatter::fem {

struct HexMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 8>> hexes;
};

// A box of ceil(extent / size) elements per side (at least one).
HexMesh boxMesh(const Vec3& lo, const Vec3& hi, double size);
// A cylinder from `base` along unit `axis`, of `radius` and `length`: an O-grid of 2m x 2m
// elements across (m = ceil(radius / size)), ceil(length / size) along. The grid lines of the
// cross-section include the two planes through the axis normal to the global axes, so a
// symmetry plane through the axis cuts along element faces.
HexMesh cylinderMesh(const Vec3& base, const Vec3& axis, double radius, double length, double size);
// A sphere of `radius` about `center`: 2m x 2m x 2m elements (m = ceil(radius / size)), an inner
// cube blended out to the sphere along the rays from the centre (no element degenerates at the
// centre or the surface); the three planes through the centre normal to the axes are grid
// planes.
HexMesh sphereMesh(const Vec3& center, double radius, double size);
// Keeps the elements whose centroid lies on side `side` (+1 above, -1 below) of the plane
// x_axis = position, and drops the nodes no element uses; throws InputError naming `what` when
// a kept element reaches across the plane (the plane cuts elements instead of running along
// their faces).
void clipMesh(HexMesh& mesh, int axis, double position, int side, double size,
              const std::string& what, const SourceLocation& where);
// Refuses (InputError naming `what`, the element and its position) an element whose Jacobian
// is not positive at each of its corners: inverted, degenerate or badly numbered.
void checkHexMesh(const HexMesh& mesh, const std::string& what, const SourceLocation& where);

}  // namespace shatter::fem
