// SPDX-License-Identifier: Apache-2.0
#include "mesh/fe_mesh.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "mesh/locality.hpp"

namespace shatter {

namespace {

int divisions(double extent, double size) {
  return std::max(1, static_cast<int>(std::ceil(extent / size - 1e-9)));
}

// Natural coordinates of node a in VTK order (the quadrilateral's are the hexahedron's first
// four).
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
int sign(int a, int d) {
  return kSign[a][d];
}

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

// The O-grid of a circle, (n + 1)^2 points: parameter (u, w) in [-1, 1]^2; |(u, w)|_inf <= 1/2
// is the inner square of half-width radius / 2, beyond it each point blends from the inner square
// to the circle.
std::vector<Eigen::Vector2d> oGridSection(double radius, int n) {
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
  return section;
}

// Unit directions at n angles 2 pi j / n about a circle (n a multiple of 4), counter-clockwise
// from (1, 0); each quadrant is the first turned by exact quarter turns, so the directions on
// the axes are exact and the planes through the centre normal to the axes are grid planes.
std::vector<Eigen::Vector2d> ringDirections(int n) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n));
  const int quarter = n / 4;
  for (int q = 0; q < 4; ++q)
    for (int j = 0; j < quarter; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / n, c = std::cos(phi), s = std::sin(phi);
      const Eigen::Vector2d d[4] = {{c, s}, {-s, c}, {-c, -s}, {s, -c}};
      out.push_back(d[q]);
    }
  return out;
}

// Elements around a ring of mean radius `mean`: a multiple of 4 near 2 pi mean / size.
int ringDivisions(double mean, double size) {
  return 4 * std::max(
                 1, static_cast<int>(std::ceil(2.0 * std::numbers::pi * mean / (4 * size) - 1e-9)));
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
  m.elements.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.elements.push_back(hexOf(i, j, k, nx, ny, index));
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
  const std::vector<Eigen::Vector2d> section = oGridSection(radius, n);
  HexMesh mesh;
  mesh.nodes.reserve(section.size() * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (const auto& s : section)
      mesh.nodes.push_back(base + s.x() * e1 + s.y() * e2 + (length * k / nz) * e3);
  auto index = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  mesh.elements.reserve(static_cast<std::size_t>(n) * n * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.elements.push_back(hexOf(i, j, k, n, n, index));
  return mesh;
}

HexMesh tubeMesh(const Vec3& base, const Vec3& axis, double innerRadius, double radius,
                 double length, double size) {
  const Vec3 e3 = axis.normalized();
  int ref = 0;  // e1 as in cylinderMesh
  for (int d = 1; d < 3; ++d)
    if (std::abs(e3[d]) < std::abs(e3[ref])) ref = d;
  Vec3 e1 = Vec3::Unit(ref) - e3[ref] * e3;
  e1.normalize();
  const Vec3 e2 = e3.cross(e1);
  const int nr = divisions(radius - innerRadius, size), nz = divisions(length, size);
  const int nt = ringDivisions(0.5 * (radius + innerRadius), size);
  const std::vector<Eigen::Vector2d> dirs = ringDirections(nt);
  HexMesh mesh;
  mesh.nodes.reserve(static_cast<std::size_t>(nr + 1) * nt * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i <= nr; ++i) {
        const double r = innerRadius + (radius - innerRadius) * i / nr;
        mesh.nodes.push_back(base + r * (dirs[j].x() * e1 + dirs[j].y() * e2) +
                             (length * k / nz) * e3);
      }
  // i along r, j counter-clockwise about e3, k along e3: a right-handed (xi, eta, zeta).
  auto index = [&](int i, int j, int k) { return i + (nr + 1) * (j % nt + nt * k); };
  mesh.elements.reserve(static_cast<std::size_t>(nr) * nt * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < nt; ++j)
      for (int i = 0; i < nr; ++i) mesh.elements.push_back(hexOf(i, j, k, nr, nt, index));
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
  mesh.elements.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) mesh.elements.push_back(hexOf(i, j, k, n, n, index));
  return mesh;
}

QuadMesh rectangleMesh(const Vec2& lo, const Vec2& hi, double size) {
  return stripMesh(Vec2(lo.x(), 0.5 * (lo.y() + hi.y())), Vec2(1, 0), 0.5 * (hi.y() - lo.y()),
                   hi.x() - lo.x(), size);
}

QuadMesh stripMesh(const Vec2& base, const Vec2& axis, double halfWidth, double length,
                   double size) {
  const Vec2 e1 = axis.normalized(), e2(-e1.y(), e1.x());
  const int nx = divisions(length, size), ny = divisions(2 * halfWidth, size);
  QuadMesh m;
  m.nodes.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.nodes.push_back(base + (length * i / nx) * e1 + (-halfWidth + 2 * halfWidth * j / ny) * e2);
  m.elements.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = i + (nx + 1) * j;
      m.elements.push_back({a, a + 1, a + nx + 2, a + nx + 1});
    }
  return m;
}

QuadMesh discMesh(const Vec2& center, double radius, double size) {
  const int n = 2 * divisions(radius, size);
  QuadMesh m;
  for (const auto& s : oGridSection(radius, n)) m.nodes.push_back(center + s);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = i + (n + 1) * j;
      m.elements.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return m;
}

QuadMesh annulusMesh(const Vec2& center, double innerRadius, double radius, double size) {
  const int nr = divisions(radius - innerRadius, size);
  const int nt = ringDivisions(0.5 * (radius + innerRadius), size);
  const std::vector<Eigen::Vector2d> dirs = ringDirections(nt);
  QuadMesh m;
  m.nodes.reserve(static_cast<std::size_t>(nr + 1) * nt);
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i <= nr; ++i)
      m.nodes.push_back(center + (innerRadius + (radius - innerRadius) * i / nr) * dirs[j]);
  auto index = [&](int i, int j) { return i + (nr + 1) * (j % nt); };
  m.elements.reserve(static_cast<std::size_t>(nr) * nt);
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < nr; ++i)  // i along r, j counter-clockwise: positive area
      m.elements.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
  return m;
}

template <int Dim>
void clipMesh(FeMesh<Dim>& mesh, int axis, double position, int side, double size,
              const std::string& what, const SourceLocation& where) {
  const double tol = 1e-6 * size;
  // Keeps the elements of `list` on the material side; refuses one the plane cuts.
  auto keep = [&](auto& list) {
    std::remove_reference_t<decltype(list)> kept;
    for (const auto& h : list) {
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
               "along element faces (a box edge on the plane, or a cylinder whose axis lies in "
               "it)";
        throw InputError(msg.str(), where);
      }
      if (side * c > 0) kept.push_back(h);
    }
    list = std::move(kept);
  };
  keep(mesh.elements);
  keep(mesh.simplices);
  std::vector<int> renumber(mesh.nodes.size(), -1);
  std::vector<Vec<Dim>> nodes;
  auto number = [&](auto& list) {
    for (auto& h : list)
      for (int& a : h) {
        if (renumber[a] < 0) {
          renumber[a] = static_cast<int>(nodes.size());
          Vec<Dim> x = mesh.nodes[a];
          if (std::abs(x[axis] - position) <= tol) x[axis] = position;
          nodes.push_back(x);
        }
        a = renumber[a];
      }
  };
  number(mesh.elements);
  number(mesh.simplices);
  mesh.nodes = std::move(nodes);
}

template <int Dim>
void checkMesh(const FeMesh<Dim>& mesh, const std::string& what, const SourceLocation& where) {
  constexpr int kN = Dim == 3 ? 8 : 4;
  if (mesh.size() == 0) throw InputError(what + ": the mesh has no elements", where);
  for (std::size_t t = 0; t < mesh.simplices.size(); ++t) {
    const auto& h = mesh.simplices[t];
    const std::size_t e = mesh.elements.size() + t;
    for (const int a : h)
      if (a < 0 || static_cast<std::size_t>(a) >= mesh.nodes.size())
        throw InputError(what + ": element " + std::to_string(e) + " names node " +
                             std::to_string(a) + ", which does not exist",
                         where);
    Vec<Dim> x[Dim + 1], c = Vec<Dim>::Zero();
    double longest = 0;
    for (int k = 0; k <= Dim; ++k) {
      x[k] = mesh.nodes[h[k]], c += x[k] / double(Dim + 1);
      for (int j = 0; j < k; ++j) longest = std::max(longest, (x[k] - x[j]).norm());
    }
    const double V = simplexMeasure(x);
    if (!(V > 1e-9 * std::pow(longest, Dim))) {
      std::ostringstream msg;
      msg << what << ": element " << e << (Dim == 3 ? " (a tetrahedron)" : " (a triangle)")
          << " at (" << c[0];
      for (int d = 1; d < Dim; ++d) msg << ", " << c[d];
      msg << ") m is inverted or degenerate (its " << (Dim == 3 ? "volume" : "area") << " is " << V
          << (Dim == 3 ? " m^3)" : " m^2)");
      throw InputError(msg.str(), where);
    }
  }
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const auto& h = mesh.elements[e];
    for (const int a : h)
      if (a < 0 || static_cast<std::size_t>(a) >= mesh.nodes.size())
        throw InputError(what + ": element " + std::to_string(e) + " names node " +
                             std::to_string(a) + ", which does not exist",
                         where);
    double longest = 0;
    for (int a = 0; a < kN; ++a)
      for (int b = a + 1; b < kN; ++b)
        longest = std::max(longest, (mesh.nodes[h[a]] - mesh.nodes[h[b]]).norm());
    for (int c = 0; c < kN; ++c) {
      // The Jacobian d x / d xi at corner c.
      Mat<Dim> J = Mat<Dim>::Zero();
      for (int a = 0; a < kN; ++a)
        for (int d = 0; d < Dim; ++d) {
          double dN = sign(a, d) / double(1 << Dim);
          for (int o = 0; o < Dim; ++o)
            if (o != d) dN *= 1 + sign(a, o) * sign(c, o);
          J.col(d) += dN * mesh.nodes[h[a]];
        }
      if (!(J.determinant() > 1e-9 * std::pow(longest, Dim))) {
        Vec<Dim> centre = Vec<Dim>::Zero();
        for (const int a : h) centre += mesh.nodes[a] / double(kN);
        std::ostringstream msg;
        msg << what << ": element " << e << " at (" << centre[0];
        for (int d = 1; d < Dim; ++d) msg << ", " << centre[d];
        msg << ") m is inverted or degenerate (its Jacobian at corner " << c << " is "
            << J.determinant() << (Dim == 3 ? " m^3)" : " m^2)");
        throw InputError(msg.str(), where);
      }
    }
  }
}

template <int Dim>
void localityOrder(FeMesh<Dim>& mesh, double cell) {
  shatter::localityOrder<Dim>(mesh.nodes, cell, mesh.elements, mesh.simplices);
}

template void localityOrder<2>(QuadMesh&, double);
template void localityOrder<3>(HexMesh&, double);
template void clipMesh<2>(QuadMesh&, int, double, int, double, const std::string&,
                          const SourceLocation&);
template void clipMesh<3>(HexMesh&, int, double, int, double, const std::string&,
                          const SourceLocation&);
template void checkMesh<2>(const QuadMesh&, const std::string&, const SourceLocation&);
template void checkMesh<3>(const HexMesh&, const std::string&, const SourceLocation&);

}  // namespace shatter
