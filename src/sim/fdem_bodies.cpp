// SPDX-License-Identifier: Apache-2.0
#include "sim/fdem_bodies.hpp"

#include <algorithm>

namespace shatter::fdem {

std::unique_ptr<Solver> buildSolver(const Config& cfg, const std::vector<int>& bodies,
                                    std::int64_t firstId) {
  const BodyConfig& first = cfg.bodies[bodies.front()];
  if (cfg.dimension != 2 || cfg.axisymmetric)
    throw InputError("solver fdem runs in plane strain: the deck needs dimension: 2", first.where);
  std::vector<std::string> names;
  for (const auto& b : cfg.bodies) names.push_back(b.name);
  auto solver = std::make_unique<Solver>(cfg.options<Options>(kName), cfg.materials, names);
  for (const int bi : bodies) {
    const BodyConfig& b = cfg.bodies[bi];
    const Material& mat = cfg.materials[b.material];
    if (mat.isExplosive())
      throw InputError("body '" + b.name + "': an explosive cannot be an FDEM body", b.where);
    if (mat.shearModulus() <= 0 && mat.bulkModulus() <= 0)
      throw InputError("body '" + b.name + "': an FDEM body needs an elastic solid", b.where);
    TriMesh mesh;
    switch (b.mesh.kind) {
      case MeshKind::Structured: {
        const auto& box = std::get<BoxSpec>(b.shape);
        mesh = structuredMesh(box.lo.head<2>(), box.hi.head<2>(), b.resolution);
        break;
      }
      case MeshKind::Unstructured:
        mesh = gmshMesh(b.shape, b.resolution);
        break;
      case MeshKind::File:
        mesh = readMsh(b.mesh.file, b.mesh.scale, b.where);
        break;
    }
    checkMesh(mesh, b.mesh.kind == MeshKind::File, "body '" + b.name + "'", b.where);
    localityOrder(mesh, b.resolution);
    solver->addBody(mesh, bi, b.material, VelocityField<2>(b.velocity, b.radialVelocity, false),
                    b.internalEnergy, b.resolution);
  }
  auto member = [&](int body) {
    return std::find(bodies.begin(), bodies.end(), body) != bodies.end();
  };
  for (const auto& [a, c] : cfg.bonded)
    if (member(a) && member(c)) solver->tie(a, c, cfg.bodies[a].where);
  for (const int bi : bodies) {
    const auto* cracks = std::any_cast<CrackSpec>(&cfg.bodies[bi].extra);
    solver->seedCracks(bi, cracks ? *cracks : CrackSpec{});
  }
  for (const auto& bc : cfg.boundaries) solver->addPlane(bc.axis, bc.position, bc.noSlip());
  solver->finalise(firstId);
  return solver;
}

}  // namespace shatter::fdem
