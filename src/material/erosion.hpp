// SPDX-License-Identifier: Apache-2.0
// Erosion criteria of a material (`erosion:`): a finite element of this material is deleted
// when any criterion given is met. Its mass and momentum stay on its nodes, or, with
// `to_particles`, leave them as one SPH particle at its centre (fem/solver.hpp). A criterion not
// given never erodes.
#pragma once
#include <limits>

namespace shatter {

struct ErosionCriteria {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  double plasticStrain = kNever;    // equivalent plastic strain
  double damage = kNever;           // damage variable (0 .. 1)
  double principalStrain = kNever;  // largest principal engineering strain, lambda_max - 1
  double timeStep = 0;              // s: an element whose stable step fell below it
  bool toParticles = false;         // an eroded element becomes an SPH particle
  bool any() const {
    return plasticStrain < kNever || damage < kNever || principalStrain < kNever || timeStep > 0;
  }
};

}  // namespace shatter
