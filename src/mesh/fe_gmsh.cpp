// SPDX-License-Identifier: Apache-2.0
#include "mesh/fe_gmsh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "mesh/gmsh_session.hpp"

namespace shatter {

namespace {

// The elements of Gmsh type `type` (nodes per element `count`) of the current model, as node
// indices of `mesh` (nodes added as first used, coordinates times `scale`).
template <int Dim, std::size_t N>
void collect(FeMesh<Dim>& mesh, std::vector<std::array<int, N>>& out, int type, double scale) {
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  std::map<std::size_t, std::size_t> where;
  for (std::size_t k = 0; k < tags.size(); ++k) where[tags[k]] = k;
  std::map<std::size_t, int> index;  // Gmsh tag -> node of the mesh
  std::vector<std::size_t> elements, nodeTags;
  gmsh::model::mesh::getElementsByType(type, elements, nodeTags);
  for (std::size_t e = 0; e + N <= nodeTags.size(); e += N) {
    std::array<int, N> el;
    for (std::size_t k = 0; k < N; ++k) {
      const std::size_t tag = nodeTags[e + k];
      auto [it, fresh] = index.try_emplace(tag, static_cast<int>(mesh.nodes.size()));
      if (fresh) {
        const std::size_t c = 3 * where.at(tag);
        Vec<Dim> x;
        for (int d = 0; d < Dim; ++d) x[d] = scale * coord[c + d];
        mesh.nodes.push_back(x);
      }
      el[k] = it->second;
    }
    out.push_back(el);
  }
}

// Positive volume (area) for every simplex (Gmsh orients them, but a file may not).
template <int Dim>
void orient(FeMesh<Dim>& mesh) {
  for (auto& t : mesh.simplices) {
    Vec<Dim> x[Dim + 1];
    for (int k = 0; k <= Dim; ++k) x[k] = mesh.nodes[t[k]];
    if (simplexMeasure(x) < 0) std::swap(t[1], t[2]);
  }
}

}  // namespace

HexMesh tetMesh(const ShapeSpec& shape, double size, const std::vector<ClipPlane>& planes,
                const std::string& what, const SourceLocation& where) {
  GmshLock session;
  gmsh::model::add("body");
  int tag = 0;
  Vec3 lo, hi;
  if (const auto* b = std::get_if<BoxSpec>(&shape)) {
    const Vec3 d = b->hi - b->lo;
    tag = gmsh::model::occ::addBox(b->lo.x(), b->lo.y(), b->lo.z(), d.x(), d.y(), d.z());
    lo = b->lo, hi = b->hi;
  } else if (const auto* s = std::get_if<SphereSpec>(&shape)) {
    tag = gmsh::model::occ::addSphere(s->center.x(), s->center.y(), s->center.z(), s->radius);
    lo = s->center.array() - s->radius, hi = s->center.array() + s->radius;
  } else {
    const auto& c = std::get<CylinderSpec>(shape);
    const Vec3 a = c.axis.normalized() * c.length;
    tag = gmsh::model::occ::addCylinder(c.base.x(), c.base.y(), c.base.z(), a.x(), a.y(), a.z(),
                                        c.radius);
    lo = c.base.cwiseMin(c.base + a).array() - c.radius;
    hi = c.base.cwiseMax(c.base + a).array() + c.radius;
  }
  // A hollow sphere or a tube: the solid less its inner one.
  int inner = 0;
  if (const auto* s = std::get_if<SphereSpec>(&shape); s && s->innerRadius > 0)
    inner =
        gmsh::model::occ::addSphere(s->center.x(), s->center.y(), s->center.z(), s->innerRadius);
  if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->innerRadius > 0) {
    const Vec3 a = c->axis.normalized() * c->length;
    inner = gmsh::model::occ::addCylinder(c->base.x(), c->base.y(), c->base.z(), a.x(), a.y(),
                                          a.z(), c->innerRadius);
  }
  if (inner > 0) {
    std::vector<std::pair<int, int>> out;
    std::vector<std::vector<std::pair<int, int>>> map;
    gmsh::model::occ::cut({{3, tag}}, {{3, inner}}, out, map);
    tag = out.front().second;
  }
  // Each plane keeps the half-space on its material side: the shape intersected with a box
  // reaching well beyond the shape on that side.
  const double margin = (hi - lo).maxCoeff() + size;
  for (const ClipPlane& p : planes) {
    Vec3 blo = lo.array() - margin, bhi = hi.array() + margin;
    if (p.side > 0)
      blo[p.axis] = p.position;
    else
      bhi[p.axis] = p.position;
    if (!(blo[p.axis] < bhi[p.axis])) continue;
    const Vec3 d = bhi - blo;
    const int half = gmsh::model::occ::addBox(blo.x(), blo.y(), blo.z(), d.x(), d.y(), d.z());
    std::vector<std::pair<int, int>> out;
    std::vector<std::vector<std::pair<int, int>>> map;
    gmsh::model::occ::intersect({{3, tag}}, {{3, half}}, out, map);
    if (out.empty())
      throw InputError(what + ": nothing of the body lies on the material side of the plane " +
                           "xyz"[p.axis] + " = " + std::to_string(p.position) + " m",
                       where);
    tag = out.front().second;
  }
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * size);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  // The explicit step is set by the smallest altitude of any tetrahedron. Gmsh's defaults
  // (Frontal-Delaunay surfaces, tetrahedra of quality below 0.3 optimised) leave slivers on a
  // curved surface: a quarter sphere of radius 6.35 mm meshed at 1.2 mm has a smallest altitude
  // of 0.32 mm against a median of 0.84 mm. Adaptive surface meshing (MeshAdapt) and optimising
  // every tetrahedron below quality 0.6 raise it to 0.54 mm with about the same count.
  gmsh::option::setNumber("Mesh.Algorithm", 1);
  gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.6);
  gmsh::model::mesh::generate(3);
  HexMesh mesh;
  collect<3, 4>(mesh, mesh.simplices, 4, 1.0);
  orient<3>(mesh);
  return mesh;
}

template <int Dim>
FeMesh<Dim> readFemMsh(const std::string& path, double scale, const SourceLocation& where) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("mesh file '" + path + "' does not exist or is not a file", where);
  GmshLock session;
  FeMesh<Dim> m;
  try {
    gmsh::open(path);
    if constexpr (Dim == 3) {
      collect<3, 8>(m, m.elements, 5, scale);  // hexahedra: Gmsh's node order is VTK's
      collect<3, 4>(m, m.simplices, 4, scale);
    } else {
      collect<2, 4>(m, m.elements, 3, scale);   // quadrilaterals
      collect<2, 3>(m, m.simplices, 2, scale);  // triangles
    }
    orient(m);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("cannot read mesh file '" + path + "': " + e.what(), where);
  } catch (...) {
    throw InputError("cannot read mesh file '" + path + "' (not a Gmsh .msh file?)", where);
  }
  if (m.size() == 0)
    throw InputError("mesh file '" + path + "' holds no " +
                         (Dim == 3 ? std::string("tetrahedron or hexahedron (Gmsh element types "
                                                 "4, 5)")
                                   : std::string("quadrilateral or triangle (Gmsh element "
                                                 "types 3, 2)")),
                     where);
  return m;
}

template FeMesh<2> readFemMsh<2>(const std::string&, double, const SourceLocation&);
template FeMesh<3> readFemMsh<3>(const std::string&, double, const SourceLocation&);

}  // namespace shatter
