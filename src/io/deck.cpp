// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/config.hpp"
#include "io/deck_limits.hpp"
#include "io/deck_parts.hpp"
#include "io/deck_warnings.hpp"
#include "io/material_reader.hpp"
#include "io/output_folder.hpp"
#include "solver/registry.hpp"

namespace shatter {

namespace {

// Speeds of bodies and walls: 100 km/s, above the fastest natural impacts (about 72 km/s) and any
// launcher; faster, the shocked material's sound speed drives the step toward nothing.
constexpr double kMaxSpeed = 1e5;

int axisIndex(const YamlReader& r, const YAML::Node& node, const std::string& letter,
              int dimension) {
  const int a = letter == "x" ? 0 : letter == "y" ? 1 : letter == "z" ? 2 : -1;
  if (a < 0 || a >= dimension)
    r.fail(node, "axis '" + letter + "' does not exist in " + std::to_string(dimension) + "D");
  return a;
}

ShapeSpec readShape(const YamlReader& r, const YAML::Node& body, int dimension,
                    const std::string& name) {
  int found = 0;
  ShapeSpec shape;
  if (const auto n = body["box"]) {
    r.allowKeys(n, {"min", "max"}, "box");
    BoxSpec b;
    b.lo = r.vector(r.require(n, "min", "box"), dimension, dim::length, "box min");
    b.hi = r.vector(r.require(n, "max", "box"), dimension, dim::length, "box max");
    for (int d = 0; d < dimension; ++d)
      if (b.hi[d] <= b.lo[d]) r.fail(n, "box of body '" + name + "' has max <= min");
    shape = b, ++found;
  }
  if (const auto n = body["sphere"]) {
    r.allowKeys(n, {"center", "radius", "inner_radius"}, "sphere");
    SphereSpec s;
    s.center = r.vector(r.require(n, "center", "sphere"), dimension, dim::length, "sphere center");
    s.radius =
        r.quantity(r.require(n, "radius", "sphere"), dim::length, "radius", Range::positive());
    s.innerRadius =
        r.quantity(n, "inner_radius", dim::length, Range{0.0, s.radius, false, true}, 0.0);
    shape = s, ++found;
  }
  if (const auto n = body["cylinder"]) {
    r.allowKeys(n, {"base", "axis", "radius", "length", "inner_radius"}, "cylinder");
    CylinderSpec c;
    c.base = r.vector(r.require(n, "base", "cylinder"), dimension, dim::length, "cylinder base");
    c.axis = r.vector(r.require(n, "axis", "cylinder"), dimension, dim::none, "cylinder axis");
    if (c.axis.norm() == 0) r.fail(n["axis"], "cylinder axis must not be zero");
    c.axis.normalize();
    c.radius =
        r.quantity(r.require(n, "radius", "cylinder"), dim::length, "radius", Range::positive());
    c.length =
        r.quantity(r.require(n, "length", "cylinder"), dim::length, "length", Range::positive());
    c.innerRadius =
        r.quantity(n, "inner_radius", dim::length, Range{0.0, c.radius, false, true}, 0.0);
    if (c.innerRadius > 0 && dimension < 3)
      r.fail(n["inner_radius"],
             "a tube (cylinder with inner_radius) needs dimension: 3; in 2D a cylinder is its "
             "axial section, a rectangle, so a tube's section is two boxes (axisymmetric: one "
             "box from the inner to the outer radius) and a ring is a sphere with inner_radius");
    shape = c, ++found;
  }
  if (found != 1)
    r.fail(body, "body '" + name + "' needs exactly one shape: box, sphere or cylinder");
  return shape;
}

// `radial_velocity: {speed, center, axis}`: outward from the centre (2D), from the axis through
// it (3D; z by default), along r (axisymmetric, which takes neither). Added to `velocity`.
void readRadialVelocity(const YamlReader& r, const YAML::Node& n, const Config& cfg,
                        BodyConfig& b) {
  const int D = cfg.dimension;
  if (cfg.axisymmetric)
    r.allowKeys(n, {"speed"}, "radial_velocity (axisymmetric: along r)");
  else if (D == 3)
    r.allowKeys(n, {"speed", "center", "axis"}, "radial_velocity");
  else
    r.allowKeys(n, {"speed", "center"}, "radial_velocity");
  RadialVelocitySpec& s = b.radialVelocity;
  s.speed = r.quantity(r.require(n, "speed", "radial_velocity"), dim::velocity, "speed",
                       Range{-kMaxSpeed, kMaxSpeed});
  if (n["center"]) s.center = r.vector(n["center"], D, dim::length, "radial_velocity center");
  if (n["axis"]) {
    s.axis = r.vector(n["axis"], D, dim::none, "radial_velocity axis");
    if (!(s.axis.norm() > 0)) r.fail(n["axis"], "the axis of a radial velocity must be non-zero");
    s.axis.normalize();
  }
  if (!(b.velocity.stableNorm() + std::abs(s.speed) <= kMaxSpeed))
    r.fail(n, "body '" + b.name + "' moves at up to " +
                  formatNumber(b.velocity.stableNorm() + std::abs(s.speed)) +
                  " m/s; the allowed range is up to " + formatNumber(kMaxSpeed) + " m/s");
}

// An axisymmetric body lies at r = x >= 0: a box may not start at negative r, a sphere or
// cylinder may not be centred there (one centred on the axis is cut by it, as by a symmetry
// plane).
void checkRadius(const YamlReader& r, const YAML::Node& body, const ShapeSpec& shape,
                 const std::string& name) {
  auto refuse = [&](const YAML::Node& at, double radius) {
    r.fail(at, "body '" + name + "' reaches negative radius r = " + formatNumber(radius) +
                   " m: an axisymmetric body lies at r = x >= 0");
  };
  if (const auto* b = std::get_if<BoxSpec>(&shape); b && b->lo[0] < 0)
    refuse(body["box"]["min"], b->lo[0]);
  if (const auto* s = std::get_if<SphereSpec>(&shape); s && s->center[0] < 0)
    refuse(body["sphere"]["center"], s->center[0]);
  if (const auto* c = std::get_if<CylinderSpec>(&shape); c && c->base[0] < 0)
    refuse(body["cylinder"]["base"], c->base[0]);
}

// Bodies of different solvers share a run where a contact stage joins them: particles meet
// the surfaces of meshed bodies (contact/particle_surface.hpp); a solver with no part in that
// contact shares a run with no other solver's bodies.
void checkSolverMix(const Config& cfg) {
  const auto meets = [](const SolverEntry& e) { return e.contact != ContactRole::None; };
  for (const auto& a : cfg.bodies)
    for (const auto& b : cfg.bodies) {
      if (a.solver == b.solver || (meets(solverEntry(a.solver)) && meets(solverEntry(b.solver))))
        continue;
      const BodyConfig& f = meets(solverEntry(a.solver)) ? b : a;
      const BodyConfig& o = &f == &a ? b : a;
      throw InputError("body '" + f.name + "' (solver " + f.solver +
                           ") shares this run with body '" + o.name + "' (solver " + o.solver +
                           "), but no contact between those solvers exists yet (solvers " +
                           solverNames(meets, " and ") + " meet through contact)",
                       f.where);
    }
  // Particles (a particle solver's, or points that bodies release) and surfaces meet through the
  // particle-surface contact, whose spring is the softer body's Young's modulus: every body of
  // such a run needs one.
  bool particles = false, surfaces = false;
  for (const auto& b : cfg.bodies) {
    const ContactRole role = solverEntry(b.solver).contact;
    particles |= role == ContactRole::Particles || releasesPoints(cfg, b);
    surfaces |= role == ContactRole::Surfaces;
  }
  if (!(particles && surfaces)) return;
  for (const auto& b : cfg.bodies)
    if (!(cfg.materials[b.material].youngsModulus() > 0))
      throw InputError("body '" + b.name + "' (solver " + b.solver +
                           ") meets the other solver's bodies through contact, whose spring needs "
                           "a positive elastic modulus; its material (" +
                           cfg.materials[b.material].name + ") has none at its reference state",
                       b.where);
}

// The keys a body may have beyond the common ones: those some solver reads, in name order.
std::vector<std::string> solverBodyKeys() {
  std::vector<std::string> keys;
  for (const SolverEntry* e : solverEntries())
    for (const auto& k : e->bodyKeys)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The deck's `bodies:`: each body's material (a preset or its own block, read once per
// distinct text), solver, resolution, shape, motion and its solver's own keys.
void readBodies(const YamlReader& r, const YAML::Node& root, const std::string& path, Config& cfg) {
  const int D = cfg.dimension;
  const YAML::Node bodies = r.require(root, "bodies", "the deck");
  if (!bodies.IsMap() || bodies.size() == 0) r.fail(bodies, "bodies must be a map of named bodies");
  const auto folders = presetFolders(path);
  std::map<std::string, int> materialIndex;
  const std::vector<std::string> extraKeys = solverBodyKeys();
  std::vector<const char*> bodyKeys{"material", "solver",          "resolution",
                                    "box",      "sphere",          "cylinder",
                                    "velocity", "internal_energy", "radial_velocity"};
  for (const auto& k : extraKeys) bodyKeys.push_back(k.c_str());
  for (const auto& kv : bodies) {
    BodyConfig b;
    b.name = kv.first.Scalar();
    const YAML::Node n = kv.second;
    b.where = r.where(kv.first);
    r.allowKeys(n, bodyKeys, "body '" + b.name + "'");
    const YAML::Node matNode = r.require(n, "material", "body '" + b.name + "'");
    const std::string key = matNode.IsScalar() ? matNode.Scalar() : YAML::Dump(matNode);
    if (auto it = materialIndex.find(key); it != materialIndex.end()) {
      b.material = it->second;
    } else {
      // The preset file, whose text the deck hash covers (a checkpoint of another preset is
      // refused on resume).
      const YAML::Node presetNode = matNode.IsScalar() ? matNode : matNode["preset"];
      std::error_code unreadable;  // e.g. a name too long for the file system: refused below
      if (presetNode && presetNode.IsScalar())
        for (const auto& f : folders)
          if (const auto file = std::filesystem::path(f) / (presetNode.Scalar() + ".yaml");
              std::filesystem::exists(file, unreadable)) {
            cfg.presetFiles.push_back(file.string());
            break;
          }
      cfg.materials.push_back(readMaterial(r, matNode, folders));
      if (cfg.materials.back().name.empty()) cfg.materials.back().name = b.name;
      b.material = materialIndex[key] = static_cast<int>(cfg.materials.size()) - 1;
    }
    b.solver = solverNames([](const SolverEntry& e) { return e.byDefault; });
    if (const auto sn = n["solver"]) {
      b.solver = r.text(sn, "solver");
      if (!findSolver(b.solver))
        r.fail(sn, "unknown solver '" + b.solver + "' (known: " + solverNames() + ")");
    }
    const SolverEntry& solver = solverEntry(b.solver);
    // 1 nm to 1000 km: below, a particle's mass and smoothing length approach underflow.
    b.resolution = r.quantity(r.require(n, "resolution", "body '" + b.name + "'"), dim::length,
                              "resolution", Range{1e-9, 1e6});
    b.shape = readShape(r, n, D, b.name);
    if (cfg.axisymmetric) checkRadius(r, n, b.shape, b.name);
    if (n["velocity"]) {
      b.velocity = r.vector(n["velocity"], D, dim::velocity, "velocity");
      if (!(b.velocity.stableNorm() <= kMaxSpeed))
        r.fail(n["velocity"],
               "body '" + b.name + "' moves at " + formatNumber(b.velocity.stableNorm()) +
                   " m/s; the allowed range is up to " + formatNumber(kMaxSpeed) + " m/s");
    }
    if (const YAML::Node rv = n["radial_velocity"]) readRadialVelocity(r, rv, cfg, b);
    b.internalEnergy =
        r.quantity(n, "internal_energy", dim::specific_energy, Range::nonNegative(), 0.0);
    for (const auto& key : extraKeys) {
      const auto& own = solver.bodyKeys;
      if (n[key] && std::find(own.begin(), own.end(), key) == own.end())
        r.fail(n[key], key + " applies to a body with solver: " +
                           solverNames(
                               [&](const SolverEntry& e) {
                                 return std::find(e.bodyKeys.begin(), e.bodyKeys.end(), key) !=
                                        e.bodyKeys.end();
                               },
                               " or "));
    }
    if (solver.readBody) solver.readBody(r, n, cfg, b);
    if (!solver.erodes && cfg.materials[b.material].erosion.any())
      r.fail(matNode, "erosion deletes finite elements: it applies to a body with solver: " +
                          solverNames([](const SolverEntry& e) { return e.erodes; }, " or "));
    cfg.bodies.push_back(b);
  }
}

// `bonded:`: pairs of bodies that act as one continuum.
void readBonded(const YamlReader& r, const YAML::Node& root, Config& cfg) {
  if (const auto bl = root["bonded"]) {
    if (!bl.IsSequence())
      r.fail(bl, "bonded must be a list of body pairs, e.g. [[target, window]]");
    for (const auto& pair : bl) {
      if (!pair.IsSequence() || pair.size() != 2)
        r.fail(pair, "each bonded entry names two bodies");
      int k[2];
      for (int m = 0; m < 2; ++m) {
        k[m] = cfg.bodyIndex(r.text(pair[m], "body"));
        if (k[m] < 0) r.fail(pair[m], "unknown body '" + pair[m].Scalar() + "'");
      }
      if (k[0] == k[1])
        r.fail(pair[1], "body '" + pair[1].Scalar() +
                            "' is bonded to itself: a bonded pair "
                            "names two different bodies");
      for (int m = 0; m < 2; ++m)
        if (!solverEntry(cfg.bodies[k[m]].solver).bonds)
          r.fail(pair[m], "body '" + pair[m].Scalar() + "' is a body of solver " +
                              cfg.bodies[k[m]].solver +
                              ", whose bodies meet through contact: they are not bonded yet");
      cfg.bonded.emplace_back(k[0], k[1]);
    }
  }
}

// `detonation:`: the programmed-burn sources; an explosive body needs one.
void readDetonations(const YamlReader& r, const YAML::Node& root, Config& cfg) {
  const int D = cfg.dimension;
  if (const auto ds = root["detonation"]) {
    if (!ds.IsSequence())
      r.fail(ds, "detonation must be a list of {point: [...]} or {plane: [...], normal: [...]}");
    for (const auto& n : ds) {
      r.allowKeys(n, {"point", "plane", "normal", "time"}, "detonation");
      DetonationConfig d;
      d.where = r.where(n);
      if (n["point"] && (n["plane"] || n["normal"]))
        r.fail(n, "a detonation is a point or a plane (plane + normal), not both");
      if (n["point"]) {
        d.point = r.vector(n["point"], D, dim::length, "point");
      } else {
        d.point = r.vector(r.require(n, "plane", "detonation plane"), D, dim::length, "plane");
        const YAML::Node nn = r.require(n, "normal", "detonation plane");
        d.normal = r.vector(nn, D, dim::none, "normal");
        if (d.normal.norm() == 0) r.fail(nn, "the normal of a detonation plane must be non-zero");
        d.normal.normalize();
      }
      d.time = r.quantity(n, "time", dim::time, Range::nonNegative(), 0.0);
      cfg.detonations.push_back(d);
    }
  }
  for (const auto& b : cfg.bodies)
    if (cfg.materials[b.material].isExplosive() && cfg.detonations.empty())
      throw InputError("body '" + b.name +
                           "' is an explosive (jwl eos) but the deck has no detonation: add "
                           "'detonation: [{point: [...]}]'",
                       b.where);
}

// `boundaries:`: symmetry (roller), fixed and stonewall planes; the axis of an axisymmetric run
// is a roller, added when the deck has none there.
void readBoundaries(const YamlReader& r, const YAML::Node& root, const YAML::Node& dimNode,
                    Config& cfg) {
  const int D = cfg.dimension;
  if (const auto bs = root["boundaries"]) {
    if (!bs.IsSequence()) r.fail(bs, "boundaries must be a list");
    for (const auto& n : bs) {
      r.allowKeys(n, {"type", "plane", "velocity", "friction", "name"}, "boundary");
      BoundaryConfig b;
      b.where = r.where(n);
      const std::string type = r.text(r.require(n, "type", "boundary"), "boundary type");
      if (type == "fixed")
        b.type = BoundaryType::Fixed;
      else if (type == "stonewall")
        b.type = BoundaryType::Stonewall;
      else if (type != "roller" && type != "symmetry")
        r.fail(n["type"],
               "unknown boundary type '" + type + "' (known: roller, symmetry, fixed, stonewall)");
      if (n["velocity"] && b.type != BoundaryType::Stonewall)
        r.fail(n["velocity"], "only a stonewall moves: a " + type + " plane has no velocity");
      b.velocity = r.quantity(n, "velocity", dim::velocity, Range{-kMaxSpeed, kMaxSpeed}, 0.0);
      if (n["friction"] && b.type != BoundaryType::Stonewall)
        r.fail(n["friction"],
               "only a stonewall has friction (a fixed plane already holds the "
               "material, a roller lets it slide)");
      b.friction = r.quantity(n, "friction", dim::none, Range{0.0, 10.0}, 0.0);
      if (n["name"] && b.type == BoundaryType::Roller)
        r.fail(n["name"], "only a stonewall or a fixed plane has a name (its force is reported)");
      b.name = "wall" + std::to_string(cfg.boundaries.size() + 1);
      if (const auto nn = n["name"]) {
        b.name = r.text(nn, "boundary name");
        const bool ok = !b.name.empty() && std::all_of(b.name.begin(), b.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
        });
        if (!ok) r.fail(nn, "a boundary name is letters, digits, '_' and '-'");
        for (const auto& other : cfg.boundaries)
          if (other.type != BoundaryType::Roller && other.name == b.name)
            r.fail(nn, "two walls are named '" + b.name + "'");
      }
      const YAML::Node plane = r.require(n, "plane", "boundary");
      const std::string text = r.text(plane, "plane");
      const auto eq = text.find('=');
      if (eq == std::string::npos) r.fail(plane, "plane must read like 'x = 40 mm'");
      std::string axis = text.substr(0, eq);
      axis.erase(0, axis.find_first_not_of(' '));
      axis.erase(axis.find_last_not_of(' ') + 1);
      b.axis = axisIndex(r, plane, axis, D);
      try {
        b.position = parseAs(text.substr(eq + 1), dim::length);
      } catch (const UnitError& e) {
        r.fail(plane, std::string("plane position: ") + e.what());
      }
      cfg.boundaries.push_back(b);
    }
  }
  // The axis of an axisymmetric run is a mirror plane: v_r reflects (a roller at r = 0). A
  // clamped axis would also stop v_z there, which no body of revolution does.
  for (const auto& b : cfg.boundaries)
    if (cfg.axisymmetric && b.axis == 0 && b.position == 0 && b.type != BoundaryType::Roller)
      throw InputError(
          "the axis r = 0 of an axisymmetric run is a roller (symmetry), not fixed or a stonewall",
          b.where);
  if (cfg.axisymmetric &&
      std::none_of(cfg.boundaries.begin(), cfg.boundaries.end(),
                   [](const BoundaryConfig& b) { return b.axis == 0 && b.position == 0; }))
    cfg.boundaries.push_back({0, 0.0, BoundaryType::Roller, 0.0, 0.0, "", r.where(dimNode)});
}

// What the solvers' capabilities and their own checks allow of the bodies, bonds and planes.
void checkSolvers(const Config& cfg) {
  const auto stonewalls = [](const SolverEntry& e) { return e.stonewalls; };
  for (const auto& bc : cfg.boundaries)
    if (bc.type == BoundaryType::Stonewall)
      for (const auto& b : cfg.bodies)
        if (!stonewalls(solverEntry(b.solver)))
          throw InputError("a stonewall acts on bodies of solver " +
                               solverNames(stonewalls, " and ") + "; body '" + b.name +
                               "' is solver " + b.solver + " (use a roller or a fixed plane)",
                           bc.where);
  for (const SolverEntry* e : solverEntries())
    if (e->checkDeck) e->checkDeck(cfg);
  checkSolverMix(cfg);
}

// `gauges:`: velocity, interface-velocity and body-velocity gauges.
void readGauges(const YamlReader& r, const YAML::Node& root, Config& cfg) {
  const int D = cfg.dimension;
  if (const auto gs = root["gauges"]) {
    if (!gs.IsMap()) r.fail(gs, "gauges must be a map of named gauges");
    for (const auto& kv : gs) {
      GaugeConfig g;
      g.name = kv.first.Scalar();
      g.where = r.where(kv.first);
      const YAML::Node n = kv.second;
      r.allowKeys(n, {"type", "body", "between", "at", "kernel"}, "gauge '" + g.name + "'");
      const std::string type = r.text(r.require(n, "type", "gauge"), "gauge type");
      auto bodyRef = [&](const YAML::Node& b) {
        const int k = cfg.bodyIndex(r.text(b, "body"));
        if (k < 0) r.fail(b, "gauge '" + g.name + "' names unknown body '" + b.Scalar() + "'");
        return k;
      };
      if (type == "velocity") {
        g.type = GaugeType::Velocity;
        g.bodies.push_back(bodyRef(r.require(n, "body", "velocity gauge")));
      } else if (type == "interface-velocity") {
        g.type = GaugeType::InterfaceVelocity;
        const YAML::Node between = r.require(n, "between", "interface-velocity gauge");
        if (!between.IsSequence() || between.size() != 2)
          r.fail(between, "between must list two bodies");
        for (const auto& b : between) g.bodies.push_back(bodyRef(b));
        if (n["kernel"]) g.kernel = readKernelType(r, n["kernel"]);
      } else if (type == "body-velocity") {
        g.type = GaugeType::BodyVelocity;
        g.bodies.push_back(bodyRef(r.require(n, "body", "body-velocity gauge")));
      } else {
        r.fail(n["type"], "unknown gauge type '" + type +
                              "' (known: velocity, interface-velocity, body-velocity)");
      }
      if (n["kernel"] && g.type != GaugeType::InterfaceVelocity)
        r.fail(n["kernel"], "only an interface-velocity gauge averages over a kernel");
      if (g.type == GaugeType::BodyVelocity) {
        if (n["at"]) r.fail(n["at"], "a body-velocity gauge averages the whole body: no 'at'");
      } else {
        g.at = r.vector(r.require(n, "at", "gauge"), D, dim::length, "gauge position");
      }
      cfg.gauges.push_back(g);
    }
  }
}

// `output:` (the frames' interval and fields, which the deck's solvers must publish) and
// `checkpoint:`.
void readOutput(const YamlReader& r, const YAML::Node& root, Config& cfg) {
  if (const auto o = root["output"]) {
    r.allowKeys(o, {"every", "fields"}, "output");
    cfg.outputEvery = r.quantity(o, "every", dim::time, Range::nonNegative(), 0.0);
    if (cfg.outputEvery > 0 && cfg.outputEvery < cfg.endTime / kMaxFrames) {
      std::ostringstream s;
      s << "output every " << cfg.outputEvery << " s writes more than " << kMaxFrames
        << " frames before end_time = " << cfg.endTime << " s; choose every >= end_time / "
        << kMaxFrames;
      r.fail(o["every"], s.str());
    }
    if (o["fields"]) {
      for (const auto& f : r.list(o["fields"], "fields")) {
        const std::string name = r.text(f, "field");
        // A field must be published by at least one of the deck's solvers.
        std::vector<std::string> known;
        bool ok = false;
        for (const auto& b : cfg.bodies)
          for (const auto& k : findSolver(b.solver)->fields) {
            ok = ok || name == k;
            if (std::find(known.begin(), known.end(), k) == known.end()) known.push_back(k);
          }
        if (!ok) {
          std::string list;
          for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
          r.fail(f, "unknown field '" + name + "' (known: " + list + ")");
        }
        cfg.fields.push_back(name);
      }
    }
  }
  if (cfg.fields.empty()) cfg.fields = {"velocity", "pressure", "density", "damage", "body"};

  if (const auto c = root["checkpoint"]) {
    r.allowKeys(c, {"every_steps", "every_minutes"}, "checkpoint");
    cfg.checkpointEverySteps =
        static_cast<long>(r.quantity(c, "every_steps", dim::none, Range::nonNegative(), 0.0));
    cfg.checkpointEveryMinutes =
        r.quantity(c, "every_minutes", dim::none, Range::nonNegative(), 0.0);
  }
}

// `analysis:`: the spall reading of an interface-velocity gauge between target and window.
// `fragments: {damage: 1, link_length: 0 m, min_pieces: 0}` (FragmentOptions, LinkRule).
FragmentOptions readFragmentOptions(const YamlReader& r, const YAML::Node& n) {
  FragmentOptions o;
  if (n.IsNull()) return o;  // `fragments:` alone: the defaults
  r.allowKeys(n, {"damage", "link_length", "min_pieces"}, "fragments");
  o.link.damage = r.quantity(n, "damage", dim::none, Range{0.0, 1.0, true, false}, o.link.damage);
  o.link.length = r.quantity(n, "link_length", dim::length, Range{0.0, 1e3}, o.link.length);
  const double m = r.quantity(n, "min_pieces", dim::none, Range{0.0, 1e9}, o.minPieces);
  if (m != std::floor(m)) r.fail(n["min_pieces"], "min_pieces must be a whole number of pieces");
  o.minPieces = static_cast<int>(m);
  return o;
}

void readAnalysis(const YamlReader& r, const YAML::Node& root, Config& cfg) {
  const int D = cfg.dimension;
  if (const auto a = root["analysis"]) {
    r.allowKeys(a, {"spall", "fragments"}, "analysis");
    if (const auto f = a["fragments"]) cfg.fragments = readFragmentOptions(r, f);
    if (const auto s = a["spall"]) {
      r.allowKeys(s, {"gauge", "target", "window", "axis", "experiment"}, "spall analysis");
      SpallConfig sc;
      sc.gauge = r.text(r.require(s, "gauge", "spall analysis"), "gauge");
      bool found = false;
      for (const auto& g : cfg.gauges)
        found = found || (g.name == sc.gauge && g.type == GaugeType::InterfaceVelocity);
      if (!found)
        r.fail(s["gauge"],
               "spall analysis needs an interface-velocity gauge named '" + sc.gauge + "'");
      for (auto [key, slot] : {std::pair{"target", &sc.target}, std::pair{"window", &sc.window}}) {
        const YAML::Node b = r.require(s, key, "spall analysis");
        *slot = cfg.bodyIndex(r.text(b, key));
        if (*slot < 0) r.fail(b, std::string("unknown body '") + b.Scalar() + "'");
      }
      sc.axis = s["axis"] ? axisIndex(r, s["axis"], r.text(s["axis"], "axis"), D) : D - 1;
      if (const auto e = s["experiment"]) {
        r.allowKeys(e, {"spall_strength", "spall_plane_above_rear_face", "source"}, "experiment");
        if (e["spall_strength"])
          sc.experimentStrength = r.quantity(e["spall_strength"], dim::pressure, "spall_strength");
        if (e["spall_plane_above_rear_face"])
          sc.experimentPlane =
              r.quantity(e["spall_plane_above_rear_face"], dim::length, "spall plane");
      }
      cfg.spall = sc;
    }
  }
}

}  // namespace

bool releasesPoints(const Config& cfg, const BodyConfig& b) {
  const SolverEntry* e = findSolver(b.solver);
  return e && e->releases && cfg.materials[b.material].erosion.toParticles;
}

int Config::bodyIndex(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string Config::deckHash() const {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const std::string& text) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  };
  add(deckText);
  for (const auto& o : overrides) add("\noverride: " + o);
  for (const auto& file : presetFiles) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    add(std::filesystem::path(file).filename().string() + '\n' + text.str());
  }
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

Config readDeck(const std::string& path) {
  Config cfg;
  cfg.file = path;
  {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read deck '" + path + "'");
    std::stringstream ss;
    ss << in.rdbuf();
    cfg.deckText = ss.str();
  }
  const YAML::Node root = loadYaml(cfg.deckText, path);
  const YamlReader r(path);
  if (!root.IsMap()) throw InputError("a deck must be a map of keys", {path, 1, 1});
  std::vector<const char*> rootKeys{
      "problem", "description", "dimension", "end_time", "bodies",     "boundaries", "gauges",
      "output",  "checkpoint",  "analysis",  "bonded",   "detonation", "time_step"};
  for (const SolverEntry* e : solverEntries()) rootKeys.push_back(e->name.c_str());
  r.allowKeys(root, rootKeys, "the deck");
  cfg.problem = root["problem"] ? r.text(root["problem"], "problem") : "unnamed";
  if (const std::string why = whyNotFolderName(cfg.problem); !why.empty())
    r.fail(root["problem"], "problem names the output folder runs/<problem>: " + why);
  const YAML::Node dimNode = r.require(root, "dimension", "the deck");
  const std::string dimText = r.text(dimNode, "dimension");
  if (dimText != "1" && dimText != "2" && dimText != "3" && dimText != "axisymmetric")
    r.fail(dimNode, "dimension must be 1, 2, 3 or axisymmetric");
  cfg.axisymmetric = dimText == "axisymmetric";
  cfg.dimension = cfg.axisymmetric ? 2 : std::stoi(dimText);
  cfg.endTime =
      r.quantity(r.require(root, "end_time", "the deck"), dim::time, "end_time", Range::positive());
  // `time_step: {minimum: 1 ns, warn_below: 0.1}`: a floor the run stops at (exit 3), and the
  // fraction of the initial step below which it warns once.
  if (const auto t = root["time_step"]) {
    r.allowKeys(t, {"minimum", "warn_below"}, "time_step");
    cfg.minimumStep = r.quantity(t, "minimum", dim::time, Range::nonNegative(), 0.0);
    cfg.stepWarning =
        r.quantity(t, "warn_below", dim::none, Range{0.0, 1.0, false, true}, cfg.stepWarning);
  }
  // Each solver's options block, read by its registration (its defaults when absent).
  for (const SolverEntry* e : solverEntries())
    cfg.solverOptions[e->name] =
        e->readOptions ? e->readOptions(r, root[e->name], cfg) : std::any{};

  readBodies(r, root, path, cfg);
  readBonded(r, root, cfg);
  readDetonations(r, root, cfg);
  readBoundaries(r, root, dimNode, cfg);
  checkSolvers(cfg);
  readGauges(r, root, cfg);
  readOutput(r, root, cfg);
  readAnalysis(r, root, cfg);
  cfg.size = checkDeckLimits(cfg);
  // Each solver's check of its bodies' geometry (an FEM body is meshed), after the size limits,
  // which refuse a mesh too large to make.
  for (const auto& b : cfg.bodies)
    if (const auto& check = solverEntry(b.solver).checkBody) check(cfg, b);
  cfg.warnings = deckWarnings(cfg);
  return cfg;
}

}  // namespace shatter
