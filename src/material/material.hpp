// SPDX-License-Identifier: Apache-2.0
// A material: an equation of state x a strength model x a failure model, with one pointwise
// update called by every solver. The model choice is a std::variant fixed when the deck is read;
// the update runs the same stages for every material (material.cpp), and the history slots of
// its models are laid out by the model types (history.hpp).
#pragma once
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "material/cohesive.hpp"
#include "material/crack_softening.hpp"
#include "material/eos.hpp"
#include "material/erosion.hpp"
#include "material/point.hpp"
#include "material/strength.hpp"

namespace shatter {

// The per-point model of a material: reference density and the three model choices, all plain
// data (trivially copyable), so a solver's arrays or a GPU kernel can take it as it is.
class MaterialModel {
 public:
  double rho0 = 0;  // reference density, kg/m^3
  Eos eos;
  Strength strength;
  Failure failure;

  // Advances deviatoric stress, pressure, plastic strain and damage over one step.
  void update(const PointKinematics& k, PointState& s) const;
  // Where the point keeps each history quantity of this material's models. Throws
  // std::length_error for a combination that needs more than kHistoryCapacity slots.
  const HistoryLayout& historyLayout() const;
  // History slots this combination of models needs (may exceed kHistoryCapacity; never throws).
  int historySlotsNeeded() const;
  // First slot of quantity q; throws std::logic_error when no model of this material keeps q.
  int historySlot(HistoryQuantity q) const;
  // Longitudinal sound speed sqrt(c_bulk^2 + 4G/(3 rho)), m/s, used for the time step.
  double soundSpeed(double rho, const PointState& s) const;
  // Specific internal energy a point of this material starts with (J/kg): the detonation energy
  // E0/rho0 of an explosive, else 0.
  double initialEnergy() const;
  bool isExplosive() const { return std::holds_alternative<JwlEos>(eos); }
  // Pressure from the EOS alone (no failure), Pa.
  double pressure(double rho, double e) const;
  double shearModulus() const;
  double bulkModulus() const;
  // Young's modulus at the reference state, 9 K G / (3 K + G); the bulk modulus K of a fluid
  // (G = 0), and 0 where K is not positive (an ideal gas at rest has no modulus).
  double youngsModulus() const;
  bool isFluid() const { return std::holds_alternative<NoStrength>(strength); }
};

static_assert(std::is_trivially_copyable_v<MaterialModel>,
              "the per-point model must stay plain data (no strings, vectors or pointers)");

// A material as the deck and the preset library describe it: its name and citations (host
// side, printed when a run uses it) with the per-point model.
class Material : public MaterialModel {
 public:
  std::string name;
  std::vector<std::string> citations;
  // Cohesive joints between the elements of an FDEM body of this material (`joints:`).
  std::optional<JointProperties> joints;
  // When an FEM element of this material is deleted (`erosion:`).
  ErosionCriteria erosion;

  const MaterialModel& model() const { return *this; }
};

}  // namespace shatter
