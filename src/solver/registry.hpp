// SPDX-License-Identifier: Apache-2.0
// Solvers by name: the one place that knows which solvers exist. A deck's body says
// `solver: NAME`; the deck reader hands the solver's options block (`NAME:`) and each of its
// bodies' own keys to the reader the solver registered, runs its checks, and asks it how many
// points a body will need; the run groups the bodies by solver and asks each registered factory
// to build one solver for its bodies. What the run needs to know of a solver beyond the
// BodySolver interface it reads from the entry's capabilities, never from its name. Adding a
// solver is one class implementing BodySolver (solver/body_solver.hpp) and one registerSolver()
// call; the built-in solvers register in sim/builtin_solvers.cpp.
//
// The entry's functions take the deck's types (io/config.hpp, io/yaml_reader.hpp), declared
// here only: the registry sits below the deck reader, which calls it, and the registrations,
// which define the functions, sit above it.
#pragma once
#include <any>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "solver/body_solver.hpp"

namespace YAML {
class Node;
}

namespace shatter {

struct Config;
struct BodyConfig;
class YamlReader;

// Builds the solver of the deck's bodies `bodies` (indices into Config::bodies); its points'
// global ids start at `firstId`.
template <int Dim>
using SolverFactory = std::function<std::unique_ptr<BodySolver<Dim>>(
    const Config&, const std::vector<int>& bodies, std::int64_t firstId)>;

// How a solver's bodies take part in the contact that joins solvers (contact/particle_surface):
// as particles pushed out of surfaces, as the surfaces, or not at all (its bodies share a run
// with no other solver's).
enum class ContactRole { None, Particles, Surfaces };

// The parameters of the particle-surface contact that a surface solver's options set.
struct SurfaceContactParameters {
  double penalty = 0, friction = 0, cfl = 0;
  double damping = 0;  // of critical (solver/friction.hpp)
};

// What a run's particles and nodes may count on, by body: how many points and elements a body
// of the solver is expected to hold before it is built.
struct BodyEstimate {
  double particles = 0, elements = 0;
};

struct SolverEntry {
  std::string name;
  std::string description;          // one line, for error messages and --help
  std::vector<std::string> fields;  // names of the fields the solver publishes
  SolverFactory<1> build1;
  SolverFactory<2> build2;
  SolverFactory<3> build3;

  // ---- The deck ----
  // The solver's options from its block `name:` of the deck (an undefined node when the deck
  // has none: the defaults), read after the deck's dimension; throws InputError at the
  // offending key. The value is what Config::options<T>(name) returns.
  std::function<std::any(const YamlReader&, const YAML::Node& block, const Config&)> readOptions;
  // The keys a body of this solver may have beyond the common ones (`mesh`, `cracks`), read by
  // readBody into BodyConfig (its mesh, and `extra` for what is the solver's alone).
  std::vector<std::string> bodyKeys;
  std::function<void(const YamlReader&, const YAML::Node& body, const Config&, BodyConfig&)>
      readBody;
  // Checks of the whole deck that concern this solver, after the bodies, bonds, boundaries and
  // detonations are read; throws InputError naming the body or plane.
  std::function<void(const Config&)> checkDeck;
  // A check that builds a body's geometry (FEM: meshes it), after the deck's size limits; throws
  // InputError, so that `shatter check` refuses what the run would.
  std::function<void(const Config&, const BodyConfig&)> checkBody;
  // Particles or elements a body of `cells` cells of its resolution asks for (deck_limits).
  std::function<BodyEstimate(const BodyConfig&, int dimension, double cells)> estimate;

  // ---- Capabilities ----
  ContactRole contact = ContactRole::None;
  // The particle-surface contact's parameters from this (surface) solver's options.
  std::function<SurfaceContactParameters(const Config&)> surfaceContact;
  // Whether a body of this solver may hand points over to another solver (FEM elements that
  // erode into particles: a material with `erosion: to_particles`), and whether this solver takes
  // them on (SPH). A run with bodies that release points gets the adopting solver even when no
  // body of the deck is its own.
  bool releases = false, adopts = false;
  bool erodes = false;     // its bodies may carry a material with erosion (deleted elements)
  bool bonds = true;       // its bodies may be bonded (one continuum with another body)
  bool stonewalls = true;  // its bodies meet stonewalls
  bool byDefault = false;  // the solver of a body that names none (one entry has it)

  template <int Dim>
  const SolverFactory<Dim>& factory() const {
    if constexpr (Dim == 1)
      return build1;
    else if constexpr (Dim == 2)
      return build2;
    else
      return build3;
  }
};

// Adds (or replaces) a solver.
void registerSolver(SolverEntry entry);
// The entry of a name, or nullptr.
const SolverEntry* findSolver(const std::string& name);
// The entry of a name that the deck reader has checked exists.
const SolverEntry& solverEntry(const std::string& name);
// Every entry, in the order of their names.
std::vector<const SolverEntry*> solverEntries();
// The names of the registered solvers for which `has` holds (all when omitted), in the order
// of their names, joined by `separator`, for messages.
std::string solverNames(const std::function<bool(const SolverEntry&)>& has = {},
                        const std::string& separator = ", ");

}  // namespace shatter
