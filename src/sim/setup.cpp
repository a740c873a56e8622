// SPDX-License-Identifier: Apache-2.0
#include "sim/setup.hpp"

#include <algorithm>
#include <cmath>

#include "contact/particle_surface.hpp"
#include "geometry/shape_specs.hpp"
#include "geometry/shapes.hpp"
#include "solver/registry.hpp"

namespace shatter {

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
  // Points that bodies release (FEM elements eroding into particles) need a solver that adopts
  // them; it joins the run when no body of the deck is its own.
  const bool releases = std::any_of(cfg.bodies.begin(), cfg.bodies.end(),
                                    [&](const auto& b) { return releasesPoints(cfg, b); });
  if (releases) {
    std::string adopter;
    for (const SolverEntry* e : solverEntries())
      if (e->adopts && adopter.empty()) adopter = e->name;
    if (std::none_of(groups.begin(), groups.end(),
                     [&](const auto& g) { return g.first == adopter; }))
      groups.emplace_back(adopter, std::vector<int>{});
  }
  // Solvers meet through contact stages: particles meet the surfaces of meshed bodies
  // (contact/particle_surface.hpp). The deck refuses a mix that no stage joins (at the body's
  // line); a Config built otherwise is refused here.
  const auto meets = [](const SolverEntry& e) { return e.contact != ContactRole::None; };
  for (const auto& [name, members] : groups) {
    const SolverEntry* entry = findSolver(name);
    if (!entry)
      throw InputError("unknown solver '" + name + "' (known: " + solverNames() + ")",
                       cfg.bodies[members[0]].where);
    if (groups.size() > 1 && !meets(*entry))
      throw InputError("bodies of solver " + name +
                           " share this run with another solver's, but no contact between those "
                           "solvers exists yet (solvers " +
                           solverNames(meets, " and ") + " meet through contact)",
                       cfg.bodies[members[0]].where);
  }
  Simulation<Dim> sim;
  std::int64_t firstId = 0;
  std::vector<int> particles, surfaces;
  const SolverEntry* surfaceSolver = nullptr;
  for (const auto& [name, members] : groups) {
    const SolverEntry& entry = solverEntry(name);
    auto solver = entry.factory<Dim>()(cfg, members, firstId);
    firstId += static_cast<std::int64_t>(solver->points().count);
    if (entry.contact == ContactRole::Surfaces && !surfaceSolver) surfaceSolver = &entry;
    (entry.contact == ContactRole::Particles ? particles : surfaces)
        .push_back(static_cast<int>(sim.solvers().size()));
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
      const SurfaceContactParameters c = surfaceSolver->surfaceContact(cfg);
      typename ParticleSurfaceContact<Dim>::Options o;
      o.penalty = c.penalty, o.friction = c.friction, o.damping = c.damping;
      o.cfl = c.cfl, o.axisymmetric = cfg.axisymmetric;
      sim.addContact(std::make_unique<ParticleSurfaceContact<Dim>>(
          particles, surfaces, std::move(youngs), std::move(density), o));
    }
  }
  return sim;
}

template Simulation<1> buildSimulation<1>(const Config&);
template Simulation<2> buildSimulation<2>(const Config&);
template Simulation<3> buildSimulation<3>(const Config&);

}  // namespace shatter
