// SPDX-License-Identifier: Apache-2.0
#include "sim/setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/particle_surface.hpp"
#include "geometry/shapes.hpp"
#include "io/deck_shapes.hpp"
#include "sim/solver_registry.hpp"

namespace shatter {

template <int Dim>
sph::Solver<Dim> buildSolver(const Config& cfg) {
  std::vector<int> all(cfg.bodies.size());
  for (std::size_t b = 0; b < all.size(); ++b) all[b] = static_cast<int>(b);
  return buildSolver<Dim>(cfg, all, 0);
}

template <int Dim>
sph::Solver<Dim> buildSolver(const Config& cfg, const std::vector<int>& bodies,
                             std::int64_t firstId) {
  std::vector<std::string> names;
  for (const auto& b : cfg.bodies) names.push_back(b.name);
  // Lattices first: the side of each boundary plane is where most of the material lies, and a
  // body is clipped to that side (a sphere centred on a symmetry plane becomes a half or a
  // quarter sphere). Points on a plane are removed too, since their mirror images would
  // coincide with them.
  std::vector<Lattice<Dim>> lattices;
  std::size_t total = 0;
  for (const int bi : bodies) {
    const auto& b = cfg.bodies[bi];
    lattices.push_back(fillLattice<Dim>(toShape<Dim>(b.shape), b.resolution));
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
      }
    if (cut) lattices[k] = fillLattice<Dim>(shape, cfg.bodies[bodies[k]].resolution, lo, hi);
  }
  auto onMaterialSide = [&](const Vec<Dim>& x, double spacing) {
    for (const auto& pl : planes)
      if (pl.side * (x[pl.axis] - pl.position) < 1e-6 * spacing) return false;
    return true;
  };

  sph::Particles<Dim> p;
  std::int64_t nextId = firstId;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const int bi = bodies[k];
    const auto& b = cfg.bodies[bi];
    const Material& mat = cfg.materials[b.material];
    const auto& lattice = lattices[k];
    std::size_t kept = 0;
    for (const auto& x : lattice.points) kept += onMaterialSide(x, lattice.spacing);
    if (kept == 0)
      throw InputError(
          "body '" + b.name + "' holds no particle at resolution " + std::to_string(b.resolution) +
              " m" + (lattice.points.empty() ? "" : " on the material side of the boundaries"),
          b.where);
    PointState s;
    s.e = b.internalEnergy + mat.initialEnergy();
    s.p = mat.isExplosive() ? 0.0 : mat.pressure(mat.rho0, s.e);  // explosives start unlit
    const double D = mat.isExplosive() ? std::get<JwlEos>(mat.eos).D : 0.0;
    for (const auto& x : lattice.points) {
      if (!onMaterialSide(x, lattice.spacing)) continue;
      if (D > 0) {
        double t = std::numeric_limits<double>::infinity();
        for (const auto& d : cfg.detonations) {
          Vec3 x3 = Vec3::Zero();
          x3.head<Dim>() = x;
          t = std::min(t, d.time + d.distance(x3) / D);
        }
        s.history[mat.historySlot(HistoryQuantity::LightingTime)] = t;
      }
      // Axisymmetric: mass per radian, rho0 r dA (the lattice cell is an area in (r, z)).
      const double mass = mat.rho0 * lattice.cellVolume * (cfg.axisymmetric ? x[0] : 1.0);
      p.addReal(x, b.velocity.head<Dim>(), mass, mat.rho0, cfg.sph.hFactor * lattice.spacing,
                lattice.spacing, s, b.material, static_cast<int>(bi), nextId++);
    }
  }
  // Statistical flaws: each point of a material with Weibull flaws gets its own strength.
  for (std::size_t mi = 0; mi < cfg.materials.size(); ++mi) {
    const auto* crack = std::get_if<CrackSoftening>(&cfg.materials[mi].failure);
    if (!crack || !crack->flaws.enabled()) continue;
    std::vector<std::size_t> index;
    std::vector<std::int64_t> ids;
    std::vector<double> volumes;
    for (std::size_t i = 0; i < p.id.size(); ++i)
      if (p.material[i] == static_cast<int>(mi)) {
        index.push_back(i);
        ids.push_back(p.id[i]);
        volumes.push_back(std::pow(p.spacing[i], 3));
      }
    const auto strength = drawFlawStrengths(crack->flaws, crack->sigma_t, ids, volumes);
    for (std::size_t k = 0; k < index.size(); ++k)
      p.state[index[k]].history[cfg.materials[mi].historySlot(HistoryQuantity::FlawStrength)] =
          strength[k];
  }
  sph::Solver<Dim> solver(cfg.sph, cfg.materials, planes, names);
  solver.particles() = std::move(p);
  for (const auto& [b1, b2] : cfg.bonded) solver.setBonded(b1, b2);
  return solver;
}

template <int Dim>
Simulation<Dim> buildSimulation(const Config& cfg) {
  // Bodies grouped by solver, in the order the solvers first appear in the deck.
  std::vector<std::pair<std::string, std::vector<int>>> groups;
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const std::string& name = cfg.bodies[b].solver;
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == name; });
    if (it == groups.end()) it = groups.insert(groups.end(), {name, {}});
    it->second.push_back(static_cast<int>(b));
  }
  // Finite elements that erode into particles need a particle solver to take them on.
  const bool toParticles = std::any_of(cfg.bodies.begin(), cfg.bodies.end(), [&](const auto& b) {
    return b.solver == "fem" && cfg.materials[b.material].erosion.toParticles;
  });
  if (toParticles &&
      std::none_of(groups.begin(), groups.end(), [](const auto& g) { return g.first == "sph"; }))
    groups.emplace_back("sph", std::vector<int>{});
  // Solvers meet through contact stages: particles (SPH) meet the surfaces of meshed bodies
  // (FEM) through contact/particle_surface.hpp. The deck refuses a mix that no stage joins (at
  // the body's line); a Config built otherwise is refused here.
  for (const auto& [name, members] : groups)
    if (groups.size() > 1 && name != "sph" && name != "fem")
      throw InputError("bodies of solver " + name +
                           " share this run with another solver's, but no contact between those "
                           "solvers exists yet (solvers sph and fem meet through contact)",
                       cfg.bodies[members[0]].where);
  Simulation<Dim> sim;
  std::int64_t firstId = 0;
  std::vector<int> particles, surfaces;
  for (const auto& [name, members] : groups) {
    const SolverEntry* entry = findSolver(name);
    if (!entry)
      throw InputError("unknown solver '" + name + "' (known: " + solverNames() + ")",
                       cfg.bodies[members[0]].where);
    auto solver = entry->factory<Dim>()(cfg, members, firstId);
    firstId += static_cast<std::int64_t>(solver->points().count);
    (name == "sph" ? particles : surfaces).push_back(static_cast<int>(sim.solvers().size()));
    sim.add(std::move(solver));
  }
  if constexpr (Dim >= 2) {
    if (!particles.empty() && !surfaces.empty()) {
      std::vector<double> youngs, density;
      for (const BodyConfig& b : cfg.bodies) {
        const Material& m = cfg.materials[b.material];
        const double E = m.youngsModulus();  // positive: the deck checks (checkSolverMix)
        youngs.push_back(E), density.push_back(m.rho0);
      }
      typename ParticleSurfaceContact<Dim>::Options o;
      o.penalty = cfg.fem.contactPenalty, o.friction = cfg.fem.contactFriction;
      o.cfl = cfg.fem.cfl, o.axisymmetric = cfg.axisymmetric;
      sim.addContact(std::make_unique<ParticleSurfaceContact<Dim>>(
          particles, surfaces, std::move(youngs), std::move(density), o));
    }
  }
  return sim;
}

template sph::Solver<1> buildSolver<1>(const Config&);
template sph::Solver<2> buildSolver<2>(const Config&);
template sph::Solver<3> buildSolver<3>(const Config&);
template sph::Solver<1> buildSolver<1>(const Config&, const std::vector<int>&, std::int64_t);
template sph::Solver<2> buildSolver<2>(const Config&, const std::vector<int>&, std::int64_t);
template sph::Solver<3> buildSolver<3>(const Config&, const std::vector<int>&, std::int64_t);
template Simulation<1> buildSimulation<1>(const Config&);
template Simulation<2> buildSimulation<2>(const Config&);
template Simulation<3> buildSimulation<3>(const Config&);

}  // namespace shatter
