// Turns a validated Config into a ready SPH solver: particle lattices for each body,
// symmetry planes on the side where the material is.
#pragma once
#include "io/config.hpp"
#include "sph/solver.hpp"

namespace shatter {

template <int Dim>
sph::Solver<Dim> buildSolver(const Config& cfg);

}  // namespace shatter
