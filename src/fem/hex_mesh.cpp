// SPDX-License-Identifier: Apache-2.0
#include "fem/hex_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shatter::fem {

namespace {

int divisions(double extent, double size) {
  return std::max(1, static_cast<int>(std::ceil(extent / size - 1e-9)));
}

// Natural coordinates of the nodes in VTK order.
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

std::array<int, 8> hexOf(int i, int j, int k, int nx, int ny, auto index) {
  (void)nx, (void)ny;
  return {index(i, j, k),
          index(i + 1, j, k),
          index(i + 1, j + 1, k),
          index(i, j + 1, k),
          index(i, j, k + 1),
          index(i + 1, j, k + 1),
          index(i + 1, j + 1, k + 1),
          index(i, j + 1, k + 1)};
}

}  // namespace

HexMesh boxMesh(const Vec3& lo, const Vec3& hi, double size) {
  const int nx = divisions(hi.x() - lo.x(), size), ny = divisions(hi.y() - lo.y(), size),
            nz = divisions(hi.z() - lo.z(), size);
  HexMesh m;
  m.nodes.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.emplace_back(lo.x() + (hi.x() - lo.x()) * i / nx,
                             lo.y() + (hi.y() - lo.y()) * j / ny,
                             lo.z() + (hi.z() - lo.z()) * k / nz);
  auto index = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  m.hexes.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.hexes.push_back(hexOf(i, j, k, nx, ny, index));
  return m;
}

HexMesh cylinderMesh(const Vec3& base, const Vec3& axis, double radius, double length,
                     double size) {
  const Vec3 e3 = axis.normalized();
  // e1 along the global axis most nearly normal to the cylinder's, e2 = e3 x e1.
  int ref = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(e3[d]) < std::abs(e3[ref])) ref = d;
  Vec3 e1 = Vec3::Unit(ref) - e3[ref] * e3;
  e1.normalize();
  const Vec3 e2 = e3.cross(e1);
  const int m = divisions(radius, size), n = 2 * m, nz = divisions(length, size);
  // The cross-section: parameter (u, w) in [-1, 1]^2; |(u, w)|_inf <= 1/2 is the inner square of
  // half-width radius / 2, beyond it each point blends from the inner square to the circle.
  std::vector<Eigen::Vector2d> section;
  section.reserve(static_cast<std::size_t>(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = -1.0 + 2.0 * i / n, w = -1.0 + 2.0 * j / n;
      const double rInf = std::max(std::abs(u), std::abs(w));
      if (rInf <= 0.5) {
        section.emplace_back(radius * u, radius * w);
        continue;
      }
      const Eigen::Vector2d dir(u, w);
      const Eigen::Vector2d onSquare = dir / rInf * (0.5 * radius);
      const Eigen::Vector2d onCircle = dir.normalized() * radius;
      const double t = (rInf - 0.5) / 0.5;
      section.push_back((1 - t) * onSquare + t * onCircle);
    }
  HexMesh mesh;
  mesh.nodes.reserve(section.size() * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (const auto& s : section)
      mesh.nodes.push_back(base + s.x() * e1 + s.y() * e2 + (length * k / nz) * e3);
  auto index = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  mesh.hexes.reserve(static_cast<std::size_t>(n) * n * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.hexes.push_back(hexOf(i, j, k, n, n, index));
  return mesh;
}

HexMesh sphereMesh(const Vec3& center, double radius, double size) {
  const int m = divisions(radius, size), n = 2 * m;
  // Parameter p in [-1, 1]^3, s = |p|_inf. Each point moves along its ray to the radius
  // r s ((1 - s) k |p| / s + s): x = r ((1 - s) k p + s^2 p / |p|). Near the centre that is the
  // cube k r p; at s = 1 the sphere. The radius grows along every ray (its slope in s,
  // r (a + 2 s (1 - a)) with a = k |p| / s <= k sqrt 3, stays positive while k sqrt 3 < 2) and the
  // map is smooth, so no element folds or degenerates; with k = 0.8 the elements at the surface
  // are 1.2 r / m deep at the faces' centres and 0.61 r / m along the cube's diagonals. The
  // planes through the centre normal to the axes are grid planes, so symmetry planes cut along
  // element faces.
  constexpr double k = 0.8;
  HexMesh mesh;
  mesh.nodes.reserve(static_cast<std::size_t>(n + 1) * (n + 1) * (n + 1));
  for (int kz = 0; kz <= n; ++kz)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 p(-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, -1.0 + 2.0 * kz / n);
        const double s = p.cwiseAbs().maxCoeff(), norm = p.norm();
        const Vec3 x = norm > 0 ? ((1 - s) * k * p + s * s / norm * p).eval() : Vec3::Zero().eval();
        mesh.nodes.push_back(center + radius * x);
      }
  auto index = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  mesh.hexes.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.hexes.push_back(hexOf(i, j, k, n, n, index));
  return mesh;
}

void clipMesh(HexMesh& mesh, int axis, double position, int side, double size,
              const std::string& what, const SourceLocation& where) {
  const double tol = 1e-6 * size;
  std::vector<std::array<int, 8>> kept;
  for (const auto& h : mesh.hexes) {
    double c = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const int a : h) {
      const double d = mesh.nodes[a][axis] - position;
      c += d, lo = std::min(lo, d), hi = std::max(hi, d);
    }
    if (lo < -tol && hi > tol) {
      std::ostringstream msg;
      msg << what << ": the plane "
          << "xyz"[axis] << " = " << position
          << " m cuts through its elements; an FEM body must end on a symmetry or fixed plane "
             "along element faces (a box edge on the plane, or a cylinder whose axis lies in it)";
      throw InputError(msg.str(), where);
    }
    if (side * c > 0) kept.push_back(h);
  }
  std::vector<int> renumber(mesh.nodes.size(), -1);
  std::vector<Vec3> nodes;
  for (auto& h : kept)
    for (int& a : h) {
      if (renumber[a] < 0) {
        renumber[a] = static_cast<int>(nodes.size());
        Vec3 x = mesh.nodes[a];
        if (std::abs(x[axis] - position) <= tol) x[axis] = position;
        nodes.push_back(x);
      }
      a = renumber[a];
    }
  mesh.nodes = std::move(nodes);
  mesh.hexes = std::move(kept);
}

void checkHexMesh(const HexMesh& mesh, const std::string& what, const SourceLocation& where) {
  if (mesh.hexes.empty()) throw InputError(what + ": the mesh has no elements", where);
  for (std::size_t e = 0; e < mesh.hexes.size(); ++e) {
    const auto& h = mesh.hexes[e];
    for (const int a : h)
      if (a < 0 || static_cast<std::size_t>(a) >= mesh.nodes.size())
        throw InputError(what + ": element " + std::to_string(e) + " names node " +
                             std::to_string(a) + ", which does not exist",
                         where);
    double longest = 0;
    for (int a = 0; a < 8; ++a)
      for (int b = a + 1; b < 8; ++b)
        longest = std::max(longest, (mesh.nodes[h[a]] - mesh.nodes[h[b]]).norm());
    for (int c = 0; c < 8; ++c) {
      // The Jacobian d x / d xi at corner c.
      Mat3 J = Mat3::Zero();
      for (int a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d) {
          double dN = kSign[a][d] / 8.0;
          for (int o = 0; o < 3; ++o)
            if (o != d) dN *= 1 + kSign[a][o] * kSign[c][o];
          J.col(d) += dN * mesh.nodes[h[a]];
        }
      if (!(J.determinant() > 1e-9 * longest * longest * longest)) {
        Vec3 centre = Vec3::Zero();
        for (const int a : h) centre += mesh.nodes[a] / 8.0;
        std::ostringstream msg;
        msg << what << ": element " << e << " at (" << centre.x() << ", " << centre.y() << ", "
            << centre.z() << ") m is inverted or degenerate (its Jacobian at corner " << c << " is "
            << J.determinant() << " m^3)";
        throw InputError(msg.str(), where);
      }
    }
  }
}

}  // namespace shatter::fem
