// SPDX-License-Identifier: Apache-2.0
#include "fem/build.hpp"

namespace shatter::fem {

HexMesh meshBody(const Config& cfg, const BodyConfig& b) {
  const std::string what = "body '" + b.name + "'";
  const Material& mat = cfg.materials[b.material];
  if (mat.isExplosive()) throw InputError(what + ": an explosive cannot be an FEM body", b.where);
  if (mat.shearModulus() <= 0)
    throw InputError(what + ": an FEM body needs a solid with a shear modulus", b.where);
  HexMesh mesh;
  if (const auto* box = std::get_if<BoxSpec>(&b.shape)) {
    mesh = boxMesh(box->lo, box->hi, b.resolution);
  } else if (const auto* cyl = std::get_if<CylinderSpec>(&b.shape)) {
    mesh = cylinderMesh(cyl->base, cyl->axis, cyl->radius, cyl->length, b.resolution);
  } else {
    const auto& sphere = std::get<SphereSpec>(b.shape);
    if (sphere.innerRadius > 0)
      throw InputError(what +
                           ": an FEM body is a box, a cylinder or a solid sphere (hex8 meshes); "
                           "a hollow sphere is not meshed yet",
                       b.where);
    mesh = sphereMesh(sphere.center, sphere.radius, b.resolution);
  }
  // Clip to the material side of each plane: the side holding most of the elements.
  for (const auto& bc : cfg.boundaries) {
    std::size_t above = 0;
    for (const auto& h : mesh.hexes) {
      double c = 0;
      for (const int a : h) c += mesh.nodes[a][bc.axis];
      above += c / 8 > bc.position;
    }
    const int side = 2 * above >= mesh.hexes.size() ? 1 : -1;
    clipMesh(mesh, bc.axis, bc.position, side, b.resolution, what, bc.where);
  }
  checkHexMesh(mesh, what, b.where);
  return mesh;
}

std::unique_ptr<Solver> buildSolver(const Config& cfg, const std::vector<int>& bodies,
                                    std::int64_t firstId) {
  const BodyConfig& first = cfg.bodies[bodies.front()];
  if (cfg.dimension != 3)
    throw InputError("solver fem runs in 3D (hex8 elements): the deck needs dimension: 3",
                     first.where);
  std::vector<std::string> names;
  for (const auto& b : cfg.bodies) names.push_back(b.name);
  auto solver = std::make_unique<Solver>(cfg.fem, cfg.materials, names);
  std::vector<std::size_t> above(cfg.boundaries.size(), 0);
  std::size_t nodes = 0;
  for (const int bi : bodies) {
    const BodyConfig& b = cfg.bodies[bi];
    const HexMesh mesh = meshBody(cfg, b);
    solver->addBody(mesh, bi, b.material, b.velocity, b.internalEnergy, b.resolution);
    for (std::size_t k = 0; k < cfg.boundaries.size(); ++k)
      for (const auto& x : mesh.nodes)
        above[k] += x[cfg.boundaries[k].axis] > cfg.boundaries[k].position;
    nodes += mesh.nodes.size();
  }
  for (std::size_t k = 0; k < cfg.boundaries.size(); ++k) {
    const auto& bc = cfg.boundaries[k];
    if (bc.type == BoundaryType::Stonewall)  // the material on the side of most nodes
      solver->addWall(bc.axis, bc.position, bc.velocity, 2 * above[k] >= nodes ? 1 : -1, bc.name,
                      bc.friction);
    else
      solver->addPlane(bc.axis, bc.position, bc.noSlip());
  }
  solver->finalise(firstId);
  return solver;
}

}  // namespace shatter::fem
