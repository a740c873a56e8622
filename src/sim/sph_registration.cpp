// SPDX-License-Identifier: Apache-2.0
// The SPH solver's registration: its deck options (the `sph:` block), the checks of a deck
// that concern its formulations, its size estimate and its factory.
#include <algorithm>

#include "io/config.hpp"
#include "io/deck_parts.hpp"
#include "sim/builtin_solvers.hpp"
#include "sim/sph_bodies.hpp"
#include "solver/registry.hpp"
#include "sph/body.hpp"

namespace shatter {

namespace {

sph::Options readOptions(const YamlReader& r, const YAML::Node& n, const Config& cfg) {
  sph::Options o;
  o.axisymmetric = cfg.axisymmetric;
  if (!n) return o;
  r.allowKeys(
      n,
      {"kernel", "h_factor", "alpha", "beta", "shear_limiter", "viscosity_switch", "alpha_min",
       "switch_decay", "artificial_stress", "artificial_stress_exponent", "xsph",
       "gradient_correction", "cfl", "sort_every", "formulation", "hourglass", "wall_penalty"},
      "sph");
  if (n["formulation"]) {
    const std::string f = r.text(n["formulation"], "formulation");
    if (f == "total-lagrangian")
      o.totalLagrangian = true;
    else if (f == "updated-lagrangian")
      o.totalLagrangian = false;
    else
      r.fail(n["formulation"],
             "unknown SPH formulation '" + f + "' (known: updated-lagrangian, total-lagrangian)");
  }
  for (const char* key : {"hourglass", "wall_penalty"})
    if (n[key] && !o.totalLagrangian)
      r.fail(n[key], std::string(key) + " needs formulation: total-lagrangian");
  o.hourglass = r.quantity(n, "hourglass", dim::none, Range{0.0, 50.0}, o.hourglass);
  o.wallPenalty = r.quantity(n, "wall_penalty", dim::none, Range{0.01, 10.0}, o.wallPenalty);
  if (o.totalLagrangian) {
    // The total-Lagrangian form has no tensile instability and keeps its particles ordered.
    for (const char* key : {"artificial_stress", "xsph"})
      if (n[key] && r.quantity(n, key, dim::none, Range{0.0, 1.0}, 0.0) > 0)
        r.fail(n[key], std::string(key) +
                           " treats the updated form's tensile instability and particle "
                           "disorder; formulation: total-lagrangian has neither");
  }
  if (n["kernel"]) o.kernel = readKernelType(r, n["kernel"]);
  o.hFactor = r.quantity(n, "h_factor", dim::none, Range{0.8, 3.0}, o.hFactor);
  o.alpha = r.quantity(n, "alpha", dim::none, Range{0.0, 10.0}, o.alpha);
  o.beta = r.quantity(n, "beta", dim::none, Range{0.0, 20.0}, o.beta);
  if (n["shear_limiter"]) {
    const std::string l = r.text(n["shear_limiter"], "shear_limiter");
    if (l == "balsara")
      o.shearLimiter = true;
    else if (l == "none")
      o.shearLimiter = false;
    else
      r.fail(n["shear_limiter"], "unknown shear limiter '" + l + "' (known: none, balsara)");
  }
  if (n["viscosity_switch"]) {
    const std::string l = r.text(n["viscosity_switch"], "viscosity_switch");
    if (l == "morris-monaghan")
      o.viscositySwitch = true;
    else if (l == "none")
      o.viscositySwitch = false;
    else
      r.fail(n["viscosity_switch"],
             "unknown viscosity switch '" + l + "' (known: none, morris-monaghan)");
  }
  for (const char* key : {"alpha_min", "switch_decay"})
    if (n[key] && !o.viscositySwitch)
      r.fail(n[key], std::string(key) + " needs viscosity_switch: morris-monaghan");
  if (o.viscositySwitch && o.alpha <= 0)
    r.fail(n["alpha"] ? n["alpha"] : n["viscosity_switch"],
           "viscosity_switch needs alpha > 0: alpha is the switch's upper bound");
  // The switch's floor lies below its upper bound, alpha.
  o.alphaMin =
      r.quantity(n, "alpha_min", dim::none, Range{0.0, o.alpha}, std::min(o.alphaMin, o.alpha));
  o.switchDecay = r.quantity(n, "switch_decay", dim::none, Range{0.01, 1.0}, o.switchDecay);
  o.artificialStress =
      r.quantity(n, "artificial_stress", dim::none, Range{0.0, 1.0}, o.artificialStress);
  o.artificialStressExponent = r.quantity(n, "artificial_stress_exponent", dim::none,
                                          Range{1.0, 10.0}, o.artificialStressExponent);
  o.xsph = r.quantity(n, "xsph", dim::none, Range{0.0, 1.0}, o.xsph);
  // true: the velocity gradient; consistent: also the stress divergence, its dual.
  if (n["gradient_correction"]) {
    const YAML::Node& g = n["gradient_correction"];
    const std::string t = r.text(g, "gradient_correction");
    if (t == "consistent")
      o.gradientCorrection = o.correctedForces = true;
    else if (t == "true" || t == "yes" || t == "on")
      o.gradientCorrection = true, o.correctedForces = false;
    else if (t == "false" || t == "no" || t == "off")
      o.gradientCorrection = o.correctedForces = false;
    else
      r.fail(g, "gradient_correction must be true, false or consistent, got '" + t + "'");
  }
  o.cfl = r.quantity(n, "cfl", dim::none, Range{0.0, 1.0, true, false}, o.cfl);
  o.sortEvery =
      static_cast<int>(r.quantity(n, "sort_every", dim::none, Range{0.0, 1e6}, o.sortEvery));
  return o;
}

// What the total-Lagrangian SPH form supports: its particles keep their reference neighbours,
// so two SPH bodies meet only where they are bonded (one continuum), and a boundary is a mirror
// in the reference configuration (a symmetry plane) or a penalty plane (a stonewall).
void checkTotalLagrangian(const Config& cfg) {
  for (const auto& b : cfg.boundaries)
    if (b.type == BoundaryType::Fixed)
      throw InputError(
          "a fixed plane is not built for formulation: total-lagrangian (use a symmetry plane or "
          "a stonewall)",
          b.where);
  std::vector<int> sph;
  for (std::size_t k = 0; k < cfg.bodies.size(); ++k)
    if (cfg.bodies[k].solver == sph::kName) sph.push_back(static_cast<int>(k));
  for (std::size_t a = 0; a < sph.size(); ++a)
    for (std::size_t b = a + 1; b < sph.size(); ++b) {
      const bool bonded = std::any_of(cfg.bonded.begin(), cfg.bonded.end(), [&](const auto& pair) {
        return (pair.first == sph[a] && pair.second == sph[b]) ||
               (pair.first == sph[b] && pair.second == sph[a]);
      });
      if (!bonded)
        throw InputError("bodies '" + cfg.bodies[sph[a]].name + "' and '" +
                             cfg.bodies[sph[b]].name +
                             "' would meet in contact, which formulation: total-lagrangian does "
                             "not model (its particles keep their neighbours): bond them or use "
                             "the updated form",
                         cfg.bodies[sph[b]].where);
    }
}

// `lattice: cubic | polar` (geometry/shapes.hpp), kept as the body's `extra` (LatticeKind). A
// polar lattice fills a disc or ring in plane strain, or a cylinder or tube in 3D.
void readBody(const YamlReader& r, const YAML::Node& n, const Config& cfg, BodyConfig& b) {
  LatticeKind kind = LatticeKind::Cubic;
  if (const YAML::Node l = n["lattice"]) {
    const std::string t = r.text(l, "lattice");
    if (t == "polar")
      kind = LatticeKind::Polar;
    else if (t != "cubic")
      r.fail(l, "unknown lattice '" + t + "' (known: cubic, polar)");
    const bool disc =
        cfg.dimension == 2 && !cfg.axisymmetric && std::holds_alternative<SphereSpec>(b.shape);
    const bool cylinder = cfg.dimension == 3 && std::holds_alternative<CylinderSpec>(b.shape);
    if (kind == LatticeKind::Polar && !disc && !cylinder)
      r.fail(l,
             "a polar lattice fills a sphere (disc or ring) in plane strain or a cylinder (solid "
             "or tube) in 3D");
  }
  b.extra = kind;
}

// Points that other solvers release move as updated-Lagrangian particles.
void checkDeck(const Config& cfg) {
  const auto& o = cfg.options<sph::Options>(sph::kName);
  if (!o.totalLagrangian) return;
  checkTotalLagrangian(cfg);
  for (const auto& b : cfg.bodies)
    if (releasesPoints(cfg, b))
      throw InputError("body '" + b.name +
                           "' erodes into particles (erosion: to_particles), which move as "
                           "updated-Lagrangian SPH: the deck's sph formulation is "
                           "total-lagrangian",
                       b.where);
}

template <int Dim>
std::unique_ptr<BodySolver<Dim>> build(const Config& cfg, const std::vector<int>& bodies,
                                       std::int64_t firstId) {
  auto solver = std::make_unique<sph::SphBodies<Dim>>(buildSolver<Dim>(cfg, bodies, firstId));
  // Points that other solvers' bodies release become this solver's particles.
  for (const auto& b : cfg.bodies)
    if (releasesPoints(cfg, b)) solver->setAdopts(true);
  return solver;
}

}  // namespace

void registerSph() {
  SolverEntry e;
  e.name = sph::kName;
  e.description = "smoothed particle hydrodynamics for solids";
  e.fields = sph::SphBodies<3>::fieldNames();
  e.build1 = build<1>, e.build2 = build<2>, e.build3 = build<3>;
  e.readOptions = [](const YamlReader& r, const YAML::Node& n, const Config& cfg) {
    return std::any(readOptions(r, n, cfg));
  };
  e.checkDeck = checkDeck;
  e.estimate = [](const BodyConfig&, int, double cells) { return BodyEstimate{cells, 0}; };
  e.bodyKeys = {"lattice"};
  e.readBody = readBody;
  e.contact = ContactRole::Particles;
  e.adopts = true;
  e.byDefault = true;
  registerSolver(std::move(e));
}

}  // namespace shatter
