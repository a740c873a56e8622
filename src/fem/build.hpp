// SPDX-License-Identifier: Apache-2.0
// Builds the FEM solver of a deck's `solver: fem` bodies: meshes them, clips them to the
// material side of the symmetry and fixed planes, and holds the nodes on those planes.
#pragma once
#include <memory>
#include <vector>

#include "fem/solver.hpp"
#include "io/config.hpp"

namespace shatter::fem {

// The hex8 mesh of FEM body `b`: generated from its shape, clipped to the material side of the
// deck's planes and checked; throws InputError (the deck reader calls it, so that `shatter check`
// refuses what the run would).
HexMesh meshBody(const Config& cfg, const BodyConfig& b);

std::unique_ptr<Solver> buildSolver(const Config& cfg, const std::vector<int>& bodies,
                                    std::int64_t firstId);

}  // namespace shatter::fem
