// SPDX-License-Identifier: Apache-2.0
// A contact stage: forces between the points of several solvers, applied after every solver
// has evaluated its own forces and before any kicks (see solver/body_solver.hpp). Contact
// between bodies of one SPH solver stays in the SPH pair loops, where it is the method's own
// stress-based particle contact; a stage joins bodies of different solvers.
#pragma once
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "solver/archive.hpp"
#include "solver/body_solver.hpp"

namespace shatter {

template <int Dim>
class ContactStage {
 public:
  virtual ~ContactStage() = default;
  // The name that prefixes its datasets in a checkpoint and its columns in the history.
  virtual std::string name() const = 0;
  // Adds contact accelerations to the solvers' points (through BodySolver::motion()) at the
  // end-of-step `time` over `dt`.
  virtual void apply(const std::vector<BodySolver<Dim>*>& solvers, double time, double dt) = 0;
  // The largest stable step of the stage's springs alone, s (infinite while nothing is near
  // contact); the run combines it with the solvers' steps as frequencies add (sim/simulation).
  virtual double stableStep() const { return std::numeric_limits<double>::infinity(); }
  // The energy the stage holds or dissipated (its `contact` term), with hasContact set.
  virtual EnergyTerms energy() const { return {}; }
  // Named scalars for history.csv and summary.json (names carry their unit).
  virtual std::vector<std::pair<std::string, double>> history() const { return {}; }
  // Seconds spent in the stage, by phase name (summary.json's phase_seconds).
  virtual PhaseSeconds phaseSeconds() const { return {}; }
  virtual void save(ArchiveWriter&) const {}
  virtual void restore(const ArchiveReader&) {}
};

}  // namespace shatter
