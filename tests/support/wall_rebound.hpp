// SPDX-License-Identifier: Apache-2.0
// A body's rebound from one wall, step by step: the wall's impulse (a kick-drift-kick step
// changes the momentum by dt (F_n + F_n+1) / 2), the least force it exerted, when it let go,
// and the worst relative error of an energy the caller defines.
#pragma once
#include <algorithm>
#include <cmath>

namespace shatter::test {

// A 20 mm elastic steel rod (Poisson ratio 0: uniaxial stress is uniaxial strain, so the 1D rod
// is exact) at 10 m/s onto a standing stonewall. One-dimensional elasticity: the wall holds the
// rod for 2 L / c, with the stress rho c v, and lets it go at the speed it came with.
inline constexpr const char* kRodOnStonewall = R"(
problem: rod-on-stonewall
dimension: 1
end_time: 16 us
bodies:
  rod:
    material: {density: 7850 kg/m^3, elastic: {young_modulus: 200 GPa, poisson_ratio: 0.0}, eos: {type: linear}, strength: {type: elastic}}
    resolution: 0.25 mm
    box: {min: [0], max: [20 mm]}
    velocity: [-10 m/s]
boundaries:
  - {type: stonewall, plane: x = 0, name: anvil}
)";

struct WallRebound {
  double worstEnergy = 0, impulse = 0, momentumChange = 0, leastForce = 0, released = -1;
};

template <class Solver, class Energy>
WallRebound reboundFromWall(Solver& solver, double endTime, Energy energy) {
  solver.initialise();
  const double e0 = energy(solver), p0 = solver.totals().momentum[0];
  WallRebound r;
  double force = solver.wallForces().at(0).normal;
  r.leastForce = force;
  while (solver.time() < endTime) {
    const double dt = solver.dt();
    solver.step();
    const double next = solver.wallForces()[0].normal;
    r.impulse += 0.5 * dt * (force + next);
    force = next;
    r.leastForce = std::min(r.leastForce, force);
    if (r.released < 0 && solver.time() > 1e-6 && force == 0) r.released = solver.time();
    r.worstEnergy = std::max(r.worstEnergy, std::abs(energy(solver) - e0) / e0);
  }
  r.momentumChange = solver.totals().momentum[0] - p0;
  return r;
}

}  // namespace shatter::test
