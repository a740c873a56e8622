// SPDX-License-Identifier: Apache-2.0
#include "sim/sph_bodies.hpp"

#include <any>
#include <cmath>

#include "core/units.hpp"
#include "geometry/shape_specs.hpp"
#include "material/initial_state.hpp"

namespace shatter {

template <int Dim>
sph::Solver<Dim> buildSolver(const Config& cfg) {
  std::vector<int> all(cfg.bodies.size());
  for (std::size_t b = 0; b < all.size(); ++b) all[b] = static_cast<int>(b);
  return buildSolver<Dim>(cfg, all, 0);
}

namespace {

// Whether the plane x_axis = position passes through a disc's centre or along a cylinder's axis.
template <int Dim>
bool throughCentre(const Shape<Dim>& shape, int axis, double position, double size) {
  const double tol = 1e-9 * size;
  if (const auto* s = std::get_if<Sphere<Dim>>(&shape))
    return std::abs(s->center[axis] - position) < tol;
  if (const auto* c = std::get_if<Cylinder<Dim>>(&shape))
    return std::abs(c->axis[axis]) < 1e-12 && std::abs(c->base[axis] - position) < tol;
  return false;
}

}  // namespace

template <int Dim>
sph::Solver<Dim> buildSolver(const Config& cfg, const std::vector<int>& bodies,
                             std::int64_t firstId) {
  const auto& options = cfg.options<sph::Options>(sph::kName);
  std::vector<std::string> names;
  for (const auto& b : cfg.bodies) names.push_back(b.name);
  // Lattices first: the side of each boundary plane is where most of the material lies, and a
  // body is clipped to that side (a sphere centred on a symmetry plane becomes a half or a
  // quarter sphere). Points on a plane are removed too, since their mirror images would
  // coincide with them.
  std::vector<Lattice<Dim>> lattices;
  std::size_t total = 0;
  auto polar = [&](int bi) {
    const auto* kind = std::any_cast<LatticeKind>(&cfg.bodies[bi].extra);
    return kind && *kind == LatticeKind::Polar;
  };
  for (const int bi : bodies) {
    const auto& b = cfg.bodies[bi];
    lattices.push_back(polar(bi) ? polarLattice<Dim>(toShape<Dim>(b.shape), b.resolution)
                                 : fillLattice<Dim>(toShape<Dim>(b.shape), b.resolution));
    total += lattices.back().points.size();
  }
  std::vector<sph::MirrorPlane> planes;
  for (const auto& bc : cfg.boundaries) {
    sph::MirrorPlane plane;
    plane.axis = bc.axis, plane.position = bc.position, plane.noSlip = bc.noSlip();
    plane.stonewall = bc.type == BoundaryType::Stonewall;
    plane.velocity = bc.velocity, plane.friction = bc.friction, plane.name = bc.name;
    std::size_t above = 0;
    for (const auto& l : lattices)
      for (const auto& x : l.points) above += x[bc.axis] > bc.position;
    // No particles yet (a solver that takes on eroded elements): its first particles decide.
    plane.side = total == 0 ? 0 : 2 * above >= total ? 1 : -1;
    // The axis of an axisymmetric run: material lies at r > 0 whatever the lattice holds.
    if (cfg.axisymmetric && bc.axis == 0 && bc.position == 0) plane.side = 1;
    planes.push_back(plane);
  }
  // A body that a plane cuts is filled again from the plane: its points then lie half a cell
  // from it, and the clipped part holds the mass it should (a lattice row on the plane would be
  // removed with its mass).
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const auto shape = toShape<Dim>(cfg.bodies[bodies[k]].shape);
    Vec<Dim> lo = std::visit([](const auto& s) { return s.lower(); }, shape);
    Vec<Dim> hi = std::visit([](const auto& s) { return s.upper(); }, shape);
    bool cut = false;
    for (const auto& pl : planes)
      if (lo[pl.axis] < pl.position && pl.position < hi[pl.axis]) {
        (pl.side > 0 ? lo : hi)[pl.axis] = pl.position;
        cut = true;
        // A polar lattice is symmetric about the planes through its centre (or along its
        // axis) normal to the global axes and has no point on them; a plane elsewhere would cut
        // its rings.
        const auto& body = cfg.bodies[bodies[k]];
        if (polar(bodies[k]) && !throughCentre(shape, pl.axis, pl.position, body.resolution))
          throw InputError("body '" + body.name + "': the plane " + "xyz"[pl.axis] + " = " +
                               formatNumber(pl.position) +
                               " m cuts its polar lattice away from its centre (axis); a polar "
                               "body may be cut only by planes through its centre (along its "
                               "axis)",
                           body.where);
      }
    if (cut && !polar(bodies[k]))
      lattices[k] = fillLattice<Dim>(shape, cfg.bodies[bodies[k]].resolution, lo, hi);
  }
  auto onMaterialSide = [&](const Vec<Dim>& x, double spacing) {
    for (const auto& pl : planes)
      if (pl.side * (x[pl.axis] - pl.position) < 1e-6 * spacing) return false;
    return true;
  };

  const std::vector<BurnSource> burns(cfg.detonations.begin(), cfg.detonations.end());
  sph::Particles<Dim> p;
  std::int64_t nextId = firstId;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const int bi = bodies[k];
    const auto& b = cfg.bodies[bi];
    const Material& mat = cfg.materials[b.material];
    const auto& lattice = lattices[k];
    const VelocityField<Dim> velocity(b.velocity, b.radialVelocity, cfg.axisymmetric);
    std::size_t kept = 0;
    for (const auto& x : lattice.points) kept += onMaterialSide(x, lattice.spacing);
    if (kept == 0)
      throw InputError(
          "body '" + b.name + "' holds no particle at resolution " + std::to_string(b.resolution) +
              " m" + (lattice.points.empty() ? "" : " on the material side of the boundaries"),
          b.where);
    for (std::size_t j = 0; j < lattice.points.size(); ++j) {
      const Vec<Dim>& x = lattice.points[j];
      if (!onMaterialSide(x, lattice.spacing)) continue;
      PointOrigin origin;
      origin.x.head<Dim>() = x;
      origin.cellSize = lattice.spacing;
      origin.key = static_cast<std::uint64_t>(nextId);
      const PointState s = initialPointState(mat, b.internalEnergy, origin, burns);
      // Axisymmetric: mass per radian, rho0 r dA (the lattice cell is an area in (r, z)).
      const double cell = lattice.volumes.empty() ? lattice.cellVolume : lattice.volumes[j];
      const double mass = mat.rho0 * cell * (cfg.axisymmetric ? x[0] : 1.0);
      p.addReal(x, velocity.at(x), mass, mat.rho0, options.hFactor * lattice.spacing,
                lattice.spacing, s, b.material, static_cast<int>(bi), nextId++);
    }
  }
  sph::Solver<Dim> solver(options, cfg.materials, planes, names);
  solver.particles() = std::move(p);
  for (const auto& [b1, b2] : cfg.bonded) solver.setBonded(b1, b2);
  return solver;
}

template sph::Solver<1> buildSolver<1>(const Config&);
template sph::Solver<2> buildSolver<2>(const Config&);
template sph::Solver<3> buildSolver<3>(const Config&);
template sph::Solver<1> buildSolver<1>(const Config&, const std::vector<int>&, std::int64_t);
template sph::Solver<2> buildSolver<2>(const Config&, const std::vector<int>&, std::int64_t);
template sph::Solver<3> buildSolver<3>(const Config&, const std::vector<int>&, std::int64_t);

}  // namespace shatter
