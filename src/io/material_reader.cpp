#include "io/material_reader.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>

namespace shatter {

namespace fs = std::filesystem;

std::vector<std::string> presetFolders(const std::string& deckFile) {
  std::vector<std::string> out;
  out.push_back((fs::path(deckFile).parent_path() / "materials").string());
  if (const char* env = std::getenv("SHATTER_MATERIALS")) out.emplace_back(env);
  out.push_back((fs::path(SHATTER_SOURCE_DIR) / "materials").string());
  return out;
}

namespace {

struct Elastic {
  double K = 0, G = 0;
};

Elastic readElastic(const YamlReader& r, const YAML::Node& n) {
  r.allowKeys(n, {"young_modulus", "poisson_ratio", "bulk_modulus", "shear_modulus"}, "elastic");
  Elastic el;
  if (n["young_modulus"]) {
    const double nu = r.quantity(r.require(n, "poisson_ratio", "elastic"), dim::none,
                                 "poisson_ratio", Range{-1.0, 0.5, true, true});
    const double E =
        r.quantity(n["young_modulus"], dim::pressure, "young_modulus", Range::positive());
    el.K = E / (3.0 * (1.0 - 2.0 * nu));
    el.G = E / (2.0 * (1.0 + nu));
    if (n["bulk_modulus"] || n["shear_modulus"])
      r.fail(n, "give either young_modulus + poisson_ratio or bulk_modulus + shear_modulus");
    return el;
  }
  if (n["poisson_ratio"]) r.fail(n["poisson_ratio"], "poisson_ratio needs young_modulus");
  el.K = r.quantity(n, "bulk_modulus", dim::pressure, Range::positive(), 0.0);
  el.G = r.quantity(n, "shear_modulus", dim::pressure, Range::nonNegative(), 0.0);
  return el;
}

Eos readEos(const YamlReader& r, const YAML::Node& n, double rho0, const Elastic& el) {
  const std::string type = r.text(r.require(n, "type", "eos"), "eos type");
  if (type == "linear") {
    r.allowKeys(n, {"type", "bulk_modulus"}, "linear eos");
    const double K = r.quantity(n, "bulk_modulus", dim::pressure, Range::positive(), el.K);
    if (K <= 0) r.fail(n, "linear eos needs bulk_modulus (or an elastic block)");
    return LinearEos{rho0, K};
  }
  if (type == "polynomial") {
    r.allowKeys(n, {"type", "k1", "k2", "k3", "tension_modulus"}, "polynomial eos");
    PolynomialEos e{rho0, 0, 0, 0, 0};
    e.K1 = r.quantity(r.require(n, "k1", "polynomial eos"), dim::pressure, "k1", Range::positive());
    e.K2 = r.quantity(n, "k2", dim::pressure, {}, 0.0);
    e.K3 = r.quantity(n, "k3", dim::pressure, {}, 0.0);
    e.T = r.quantity(n, "tension_modulus", dim::pressure, Range::positive(), e.K1);
    return e;
  }
  if (type == "mie-gruneisen") {
    r.allowKeys(n, {"type", "c0", "s", "gamma0"}, "mie-gruneisen eos");
    MieGruneisenEos e{rho0, 0, 0, 0};
    e.c0 =
        r.quantity(r.require(n, "c0", "mie-gruneisen eos"), dim::velocity, "c0", Range::positive());
    e.s = r.quantity(r.require(n, "s", "mie-gruneisen eos"), dim::none, "s", Range::nonNegative());
    e.gamma0 = r.quantity(r.require(n, "gamma0", "mie-gruneisen eos"), dim::none, "gamma0",
                          Range::nonNegative());
    return e;
  }
  if (type == "ideal-gas") {
    r.allowKeys(n, {"type", "gamma"}, "ideal-gas eos");
    return IdealGasEos{r.quantity(r.require(n, "gamma", "ideal-gas eos"), dim::none, "gamma",
                                  Range{1.0, 10.0, true, false})};
  }
  r.fail(n["type"],
         "unknown eos type '" + type + "' (known: linear, polynomial, mie-gruneisen, ideal-gas)");
}

Strength readStrength(const YamlReader& r, const YAML::Node& n, const Elastic& el) {
  const std::string type = r.text(r.require(n, "type", "strength"), "strength type");
  if (type == "none") {
    r.allowKeys(n, {"type"}, "strength");
    return NoStrength{};
  }
  if (el.G <= 0) r.fail(n, "strength '" + type + "' needs a shear modulus in the elastic block");
  if (type == "elastic") {
    r.allowKeys(n, {"type"}, "elastic strength");
    return ElasticStrength{el.G};
  }
  if (type == "von-mises") {
    r.allowKeys(n, {"type", "yield_stress"}, "von-mises strength");
    return VonMisesStrength{el.G, r.quantity(r.require(n, "yield_stress", "von-mises strength"),
                                             dim::pressure, "yield_stress", Range::positive())};
  }
  r.fail(n["type"], "unknown strength type '" + type + "' (known: none, elastic, von-mises)");
}

Failure readFailure(const YamlReader& r, const YAML::Node& n) {
  const std::string type = r.text(r.require(n, "type", "failure"), "failure type");
  if (type == "none") {
    r.allowKeys(n, {"type"}, "failure");
    return NoFailure{};
  }
  if (type == "crack-softening") {
    r.allowKeys(n, {"type", "tensile_strength", "fracture_energy"}, "crack-softening failure");
    CrackSoftening c;
    c.sigma_t = r.quantity(r.require(n, "tensile_strength", "crack-softening failure"),
                           dim::pressure, "tensile_strength", Range::positive());
    c.G_f = r.quantity(r.require(n, "fracture_energy", "crack-softening failure"),
                       dim::energy_per_area, "fracture_energy", Range::positive());
    return c;
  }
  r.fail(n["type"], "unknown failure type '" + type + "' (known: none, crack-softening)");
}

// Merges the top-level blocks of `over` onto `base` (a preset), returning a new map.
YAML::Node overlay(const YAML::Node& base, const YAML::Node& over) {
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over)
    if (kv.first.as<std::string>() != "preset") out[kv.first.as<std::string>()] = kv.second;
  return out;
}

}  // namespace

Material readMaterial(const YamlReader& deck, const YAML::Node& node,
                      const std::vector<std::string>& folders) {
  YamlReader r = deck;
  YAML::Node spec = node;
  std::string presetName;
  if (node.IsScalar() || (node.IsMap() && node["preset"])) {
    const YAML::Node nameNode = node.IsScalar() ? node : node["preset"];
    presetName = deck.text(nameNode, "material preset");
    std::string path;
    for (const auto& f : folders)
      if (fs::exists(fs::path(f) / (presetName + ".yaml"))) {
        path = (fs::path(f) / (presetName + ".yaml")).string();
        break;
      }
    if (path.empty()) {
      std::string list;
      for (const auto& f : folders) list += "\n  " + f;
      deck.fail(nameNode, "unknown material '" + presetName + "': no " + presetName +
                              ".yaml in the preset folders:" + list);
    }
    YAML::Node preset;
    try {
      preset = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw InputError(e.msg, {path, e.mark.line + 1, e.mark.column + 1});
    }
    if (node.IsScalar()) {
      r = YamlReader(path);
      spec = preset;
    } else {
      spec = overlay(preset, node);  // positions of inline blocks stay those of the deck
    }
  }
  r.allowKeys(spec,
              {"name", "preset", "description", "density", "elastic", "eos", "strength", "failure",
               "citations"},
              "material");
  Material m;
  m.name = spec["name"] ? r.text(spec["name"], "name") : presetName;
  m.rho0 = r.quantity(r.require(spec, "density", "material"), dim::density, "density",
                      Range::positive());
  const Elastic el = spec["elastic"] ? readElastic(r, spec["elastic"]) : Elastic{};
  m.eos = readEos(r, r.require(spec, "eos", "material"), m.rho0, el);
  m.strength = spec["strength"] ? readStrength(r, spec["strength"], el) : Strength{NoStrength{}};
  m.failure = spec["failure"] ? readFailure(r, spec["failure"]) : Failure{NoFailure{}};
  if (std::holds_alternative<CrackSoftening>(m.failure) && m.bulkModulus() <= 0)
    r.fail(spec["failure"], "crack-softening needs a solid equation of state");
  if (spec["citations"])
    for (const auto& c : spec["citations"]) m.citations.push_back(r.text(c, "citation"));
  return m;
}

}  // namespace shatter
