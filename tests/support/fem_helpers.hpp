// SPDX-License-Identifier: Apache-2.0
// Test helpers of the FEM tests: a linear elastic material from (rho, E, nu), and one step of a
// solver through its drift / evaluate / kick phases.
#pragma once
#include "material/material.hpp"

namespace shatter::test {

inline Material elastic(double rho, double E, double nu) {
  Material m;
  m.name = "elastic";
  m.rho0 = rho;
  m.eos = LinearEos{rho, E / (3 * (1 - 2 * nu))};
  m.strength = ElasticStrength{E / (2 * (1 + nu))};
  return m;
}

template <class Solver>
void step(Solver& s, double& t, double dt) {
  s.drift(dt);
  s.evaluate(t + dt, dt);
  s.kick(t + dt, dt);
  t += dt;
}

}  // namespace shatter::test
