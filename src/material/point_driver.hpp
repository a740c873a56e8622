// SPDX-License-Identifier: Apache-2.0
// Material-point driver: takes one material point along a prescribed strain path, with mixed
// stress/strain control where the path needs it, through the same Material::update the solvers
// call. Used by `shatter material-test` and by the material verification tests.
//
// Paths (x is the loading axis; compression and compressive strain are positive in the driven
// measure, stresses are Cauchy with tension positive):
//   uniaxial-strain  D = -r e_x e_x;                         measure: axial log strain
//   uniaxial-stress  D_xx = -r, sigma_yy = sigma_zz = 0;     measure: axial log strain
//   pure-shear       D = r/2 (e_x e_y + e_y e_x), no spin;   measure: engineering shear gamma
//   hydrostatic      D = -r/3 I;                             measure: mu = rho/rho0 - 1
//   triaxial         first hydrostatic to the confining pressure (stress control), then
//                    D_xx = -r with sigma_yy = sigma_zz = -P_conf; measure: axial log strain
// A path has one or more legs: the driven measure goes from its current value to each target in
// turn (a leg back to a lower value unloads).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "material/material.hpp"

namespace shatter {

enum class LoadPath { UniaxialStrain, UniaxialStress, PureShear, Hydrostatic, Triaxial };

// Parses a path name ("uniaxial-strain", ...); throws std::invalid_argument listing the names.
LoadPath parseLoadPath(const std::string& name);
std::string loadPathName(LoadPath path);

struct DriverOptions {
  LoadPath path = LoadPath::UniaxialStrain;
  std::vector<double> targets;  // driven measure at the end of each leg
  double rate = 1e3;            // rate of the driven measure, 1/s
  double confining = 0;         // triaxial confining pressure, Pa
  double temperature = 0;       // initial temperature, K (0: the model's room temperature)
  double cellSize = 1e-3;       // cell size seen by regularised failure models, m
  int stepsPerLeg = 4000;       // at least this many steps per leg
  int samplesPerLeg = 400;      // rows recorded per leg
  // Called every kProgressEvery steps and at the end with the steps done and the steps in all.
  std::function<void(long done, long total)> progress;
  static constexpr long kProgressEvery = 4096;
};

// One recorded state.
struct DriverSample {
  double time = 0;             // s
  double measure = 0;          // the driven measure (see above)
  Vec3 strain = Vec3::Zero();  // accumulated logarithmic strains xx, yy, zz (tension positive)
  Mat3 sigma = Mat3::Zero();   // Cauchy stress, Pa
  double pressure = 0;         // Pa, compression positive
  double q = 0;                // von Mises equivalent stress, Pa
  double epsP = 0, damage = 0, temperature = 0;
  double mu = 0;    // rho/rho0 - 1
  double rho = 0;   // kg/m^3
  double rate = 0;  // equivalent strain rate sqrt(2/3 D':D'), 1/s
};

// Runs the path and returns the samples (the first is the initial state). Throws InputError when
// an option is out of range and std::runtime_error when the mixed control cannot be satisfied.
std::vector<DriverSample> drivePoint(const Material& m, const DriverOptions& opt);

// Writes samples as CSV (header + one row per sample, SI units).
void writeDriverCsv(const std::string& file, const std::vector<DriverSample>& samples);

}  // namespace shatter
