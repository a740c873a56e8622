// SPDX-License-Identifier: Apache-2.0
// The typed, validated form of a deck. Vectors are stored with three components; a run of
// dimension d uses the first d.
#pragma once
#include <any>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analysis/fragments.hpp"
#include "core/error.hpp"
#include "core/types.hpp"
#include "geometry/kernel.hpp"
#include "geometry/shape_specs.hpp"
#include "geometry/velocity_field.hpp"
#include "material/initial_state.hpp"
#include "material/material.hpp"
#include "mesh/mesh_spec.hpp"

namespace shatter {

struct BodyConfig {
  std::string name;
  std::string solver;  // a registered solver (solver/registry.hpp)
  int material = 0;    // index into Config::materials
  ShapeSpec shape;
  double resolution = 0;  // particle spacing, m
  Vec3 velocity = Vec3::Zero();
  RadialVelocitySpec radialVelocity;  // `radial_velocity:`, added to `velocity`
  double internalEnergy = 0;          // initial specific internal energy, J/kg
  MeshSpec mesh;  // a meshed body's mesh (`mesh:`); resolution is its element size
  // What the body's solver read of its own keys (the FDEM solver: its pre-existing cracks).
  std::any extra;
  SourceLocation where;
};

// A plane x[axis] = position (+ velocity t for a stonewall). A roller (symmetry plane) holds
// the normal velocity and lets the material slide; a fixed plane holds the whole velocity and
// carries tension (a clamped support); a stonewall is a rigid wall that pushes and never pulls.
enum class BoundaryType { Roller, Fixed, Stonewall };

struct BoundaryConfig {
  int axis = 0;
  double position = 0;
  BoundaryType type = BoundaryType::Roller;
  double velocity = 0;  // stonewall: the wall's velocity along the axis, m/s
  double friction = 0;  // stonewall: Coulomb friction coefficient
  std::string name;     // stonewall and fixed: names the wall's force in history.csv
  SourceLocation where;
  bool noSlip() const { return type == BoundaryType::Fixed; }
};

// A programmed-burn source of the deck (material/initial_state.hpp), with its place in the deck.
struct DetonationConfig : BurnSource {
  SourceLocation where;
};

// Velocity: the particle of a body nearest to a point; InterfaceVelocity: a kernel average at a
// moving point between two bodies (VISAR at a window); BodyVelocity: the mass-weighted mean
// velocity of a whole body (a projectile's residual velocity).
enum class GaugeType { Velocity, InterfaceVelocity, BodyVelocity };

struct GaugeConfig {
  std::string name;
  GaugeType type = GaugeType::Velocity;
  std::vector<int> bodies;  // one body (velocity, body-velocity) or two (interface-velocity)
  Vec3 at = Vec3::Zero();
  // The weight of an interface gauge's average over the points near it (`kernel:`), over the
  // support of each point's own smoothing length.
  KernelType kernel = KernelType::CubicSpline;
  SourceLocation where;
};

struct SpallConfig {
  std::string gauge;  // an interface-velocity gauge between target and window
  int target = -1, window = -1;
  int axis = 1;                                               // impact direction
  std::optional<double> experimentStrength, experimentPlane;  // Pa; m above the rear face
};

// What a deck asks for, estimated from its shapes before anything is built (io/deck_limits.hpp).
struct SizeEstimate {
  double particles = 0;  // SPH particles, before the boundaries clip the bodies
  double elements = 0;   // FDEM triangles
  double bytes = 0;      // memory of a run
};

// The most frames an output interval may ask for before the end time: beyond, a run only fills
// the disk, and an interval far below the time steps never advances its schedule.
inline constexpr double kMaxFrames = 1e5;

struct Config {
  std::string file, problem, deckText;
  int dimension = 2;
  // `dimension: axisymmetric`: a 2D run in the meridian plane (r, z) = (x, y) of a body of
  // revolution (sph.axisymmetric is set too); the deck adds a roller plane on the axis x = 0.
  bool axisymmetric = false;
  double endTime = 0;
  // Each registered solver's options (its deck block, or its defaults), by solver name: the
  // value its registration's readOptions returned (solver/registry.hpp).
  std::map<std::string, std::any> solverOptions;
  std::vector<Material> materials;
  std::vector<BodyConfig> bodies;
  std::vector<BoundaryConfig> boundaries;
  std::vector<std::pair<int, int>> bonded;  // body pairs that act as one continuum
  std::vector<GaugeConfig> gauges;
  double outputEvery = 0;  // s; 0: first and last frame only
  std::vector<std::string> fields;
  double minimumStep = 0;    // s; 0: none (time_step: {minimum})
  double stepWarning = 0.1;  // warn once when the step falls below this fraction of the initial
  long checkpointEverySteps = 0;
  double checkpointEveryMinutes = 0;
  std::optional<SpallConfig> spall;
  // `analysis: {fragments: {...}}`: fragments identified at every frame (analysis/fragments.hpp).
  std::optional<FragmentOptions> fragments;
  std::vector<DetonationConfig> detonations;

  // Changes made to the deck's values after reading it, in words ("bodies.sphere.velocity =
  // [0, 0, -350] m/s"; `shatter ballistic-limit`): part of the hash and of summary.json.
  std::vector<std::string> overrides;
  std::vector<std::string> presetFiles;  // the material presets the deck uses
  SizeEstimate size;
  std::vector<std::string> warnings;  // io/deck_warnings.hpp: printed, and in summary.json

  // The options of solver `solver`, of the type its registration reads.
  template <class T>
  const T& options(const std::string& solver) const {
    return std::any_cast<const T&>(solverOptions.at(solver));
  }
  template <class T>
  T& options(const std::string& solver) {
    return std::any_cast<T&>(solverOptions.at(solver));
  }

  int bodyIndex(const std::string& name) const;
  // FNV-1a 64 of the deck text, its overrides and each preset file it uses (name and text), hex.
  std::string deckHash() const;
};

// Whether body `b` hands points over to another solver: its solver releases them
// (solver/registry.hpp) and its material erodes into particles.
bool releasesPoints(const Config& cfg, const BodyConfig& b);

// Reads and validates a deck; throws InputError naming file:line:col.
Config readDeck(const std::string& path);

}  // namespace shatter
