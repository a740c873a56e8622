// SPDX-License-Identifier: Apache-2.0
#include "io/fem_deck.hpp"

namespace shatter {

void readFemOptions(const YamlReader& r, const YAML::Node& n, fem::Options& o) {
  r.allowKeys(
      n,
      {"hourglass", "hourglass_coefficient", "bulk_viscosity_quadratic", "bulk_viscosity_linear",
       "contact_penalty", "contact_friction", "self_contact", "cfl"},
      "fem");
  if (const YAML::Node h = n["hourglass"]) {
    const std::string type = r.text(h, "hourglass");
    if (type == "viscous")
      o.hourglass = fem::Hourglass::Viscous;
    else if (type == "stiffness")
      o.hourglass = fem::Hourglass::Stiffness;
    else
      r.fail(h, "unknown hourglass control '" + type + "' (known: viscous, stiffness)");
  }
  // Above a quarter the stiffness form's hourglass frequency approaches the element's own, which
  // the time step does not allow for.
  o.hourglassCoefficient =
      r.quantity(n, "hourglass_coefficient", dim::none, Range{0.0, 0.25}, o.hourglassCoefficient);
  o.quadraticViscosity =
      r.quantity(n, "bulk_viscosity_quadratic", dim::none, Range{0.0, 10.0}, o.quadraticViscosity);
  o.linearViscosity =
      r.quantity(n, "bulk_viscosity_linear", dim::none, Range{0.0, 10.0}, o.linearViscosity);
  o.contactPenalty =
      r.quantity(n, "contact_penalty", dim::none, Range{0.01, 100.0}, o.contactPenalty);
  o.contactFriction =
      r.quantity(n, "contact_friction", dim::none, Range{0.0, 10.0}, o.contactFriction);
  if (const YAML::Node sc = n["self_contact"]) {
    const std::string type = r.text(sc, "self_contact");
    if (type == "eroding")
      o.selfContact = fem::SelfContact::Eroding;
    else if (type == "all")
      o.selfContact = fem::SelfContact::All;
    else if (type == "none")
      o.selfContact = fem::SelfContact::None;
    else
      r.fail(sc, "unknown self_contact '" + type + "' (known: eroding, all, none)");
  }
  o.cfl = r.quantity(n, "cfl", dim::none, Range{0.0, 1.0, true, false}, o.cfl);
}

}  // namespace shatter
