// SPDX-License-Identifier: Apache-2.0
// The final state is bitwise identical for 1 and 2 threads (gather-only loops, fixed order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "support/deck.hpp"

using namespace shatter;

namespace {

constexpr const char* kDeck = R"(
problem: determinism
dimension: 3
end_time: 1 ms
sph: {artificial_stress: 0.3, xsph: 0.3, gradient_correction: consistent, sort_every: 20, shear_limiter: balsara,
      viscosity_switch: morris-monaghan}
boundaries:
  - {type: roller, plane: x = -6 mm}
  - {type: stonewall, plane: z = -4 mm, velocity: 20 m/s}
bodies:
  ball:
    material: copper-mie-gruneisen
    resolution: 1 mm
    sphere: {center: [0, 0, 5 mm], radius: 3 mm}
    velocity: [0, 0, -400 m/s]
  plate:
    material: westerly-granite
    resolution: 1 mm
    box: {min: [-6 mm, -6 mm, -4 mm], max: [6 mm, 6 mm, 1.5 mm]}
)";

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b, std::size_t n) {
  return std::memcmp(a.data(), b.data(), n * sizeof(T)) == 0;
}

// The total-Lagrangian formulation: a ball on a moving penalty stonewall, beside a symmetry
// plane whose images are reference mirrors.
constexpr const char* kTotalLagrangianDeck = R"(
problem: determinism-tl
dimension: 3
end_time: 1 ms
sph: {formulation: total-lagrangian, shear_limiter: balsara, hourglass: 1}
boundaries:
  - {type: symmetry, plane: x = 0}
  - {type: stonewall, plane: z = 2 mm, velocity: 20 m/s, friction: 0.2}
bodies:
  ball:
    material: copper-ofhc-johnson-cook
    resolution: 0.75 mm
    sphere: {center: [0, 0, 5 mm], radius: 3 mm}
    velocity: [0, 50 m/s, -300 m/s]
)";

sph::Solver<3> runWith(int threads, int steps, const char* deck = kDeck) {
  omp_set_num_threads(threads);
  auto solver = buildSolver<3>(test::deckFromText(deck));
  solver.initialise();
  for (int s = 0; s < steps; ++s) solver.step();
  return solver;
}

}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveTheSameBits) {
  const int before = omp_get_max_threads();
  const auto one = runWith(1, 120);
  const auto two = runWith(2, 120);
  omp_set_num_threads(before);
  const auto& a = one.particles();
  const auto& b = two.particles();
  ASSERT_EQ(a.nReal, b.nReal);
  const std::size_t n = a.nReal;
  EXPECT_TRUE(sameBits(a.id, b.id, n));
  EXPECT_TRUE(sameBits(a.x, b.x, n));
  EXPECT_TRUE(sameBits(a.v, b.v, n));
  EXPECT_TRUE(sameBits(a.rho, b.rho, n));
  EXPECT_TRUE(sameBits(a.state, b.state, n));
  EXPECT_EQ(one.dt(), two.dt());
  EXPECT_EQ(one.boundaryWork(), two.boundaryWork());  // the moving wall's work
  EXPECT_NE(one.boundaryWork(), 0.0);
  // The run did something: the ball has slowed and the plate moves.
  double vmax = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (a.body[i] == 1) vmax = std::max(vmax, a.v[i].norm());
  EXPECT_GT(vmax, 10.0);
}

TEST(Determinism, TotalLagrangianOneAndTwoThreadsGiveTheSameBits) {
  const int before = omp_get_max_threads();
  const auto one = runWith(1, 150, kTotalLagrangianDeck);
  const auto two = runWith(2, 150, kTotalLagrangianDeck);
  omp_set_num_threads(before);
  const auto& a = one.particles();
  const auto& b = two.particles();
  ASSERT_EQ(a.nReal, b.nReal);
  const std::size_t n = a.nReal;
  EXPECT_TRUE(sameBits(a.x, b.x, n));
  EXPECT_TRUE(sameBits(a.v, b.v, n));
  EXPECT_TRUE(sameBits(a.rho, b.rho, n));
  EXPECT_TRUE(sameBits(a.state, b.state, n));
  EXPECT_EQ(one.dt(), two.dt());
  EXPECT_EQ(one.budgets().hourglassWork, two.budgets().hourglassWork);
  EXPECT_EQ(one.boundaryWork(), two.boundaryWork());
  EXPECT_NE(one.boundaryWork(), 0.0);  // the wall pushed
  double epsMax = 0;
  for (std::size_t i = 0; i < n; ++i) epsMax = std::max(epsMax, a.state[i].eps_p);
  EXPECT_GT(epsMax, 0.05);  // and the ball flowed
}
