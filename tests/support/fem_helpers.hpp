// SPDX-License-Identifier: Apache-2.0
// Test helpers of the FEM tests: a linear elastic material from (rho, E, nu), one step of a
// solver through its drift / evaluate / kick phases, and the patch test's uniform stress.
#pragma once
#include <gtest/gtest.h>

#include <cmath>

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

// The patch test's first half: every node of `s` moves with velocity field(x) (a linear field),
// one drift and evaluate of 0.1 us; every element's stress must equal element 0's to 1e-9 of its
// largest component. Returns element 0's stress.
template <class Solver, class Field>
Mat3 expectUniformStress(Solver& s, const Field& field) {
  for (std::size_t n = 0; n < s.nodeCount(); ++n) s.velocities()[n] = field(s.positions()[n]);
  const double dt = 1e-7;
  s.drift(dt);
  s.evaluate(dt, dt);
  const Mat3 sigma0 = s.state(0).sigma();
  const double scale = sigma0.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e3);
  for (std::size_t e = 0; e < s.elementCount(); ++e)
    EXPECT_LT((s.state(e).sigma() - sigma0).cwiseAbs().maxCoeff(), 1e-9 * scale) << e;
  return sigma0;
}

}  // namespace shatter::test
