// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "sim/setup.hpp"
#include "solver/step_collapse.hpp"
#include "support/deck.hpp"

using namespace shatter;

namespace {

// The message of the InstabilityError thrown by checkStepCollapse, or "" when none is thrown.
std::string collapse(double next, double reference, double time) {
  try {
    checkStepCollapse(next, reference, time);
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StepCollapse, AcceptsAStepNearItsReference) {
  EXPECT_EQ(collapse(1e-9, 2e-9, 1e-6), "");
  EXPECT_EQ(collapse(2e-13, 1e-9, 0.0), "");  // 2e-4 of the reference
}

TEST(StepCollapse, FiresOnAFallBelowTenToTheMinusFour) {
  EXPECT_NE(collapse(1e-14, 1e-9, 1e-6).find("collapsed"), std::string::npos);
}

// A reference that is itself zero or subnormal (a body 1e-320 m wide) must not hide the fall.
TEST(StepCollapse, FiresAtZeroAndSubnormalSteps) {
  EXPECT_NE(collapse(0.0, 0.0, 0.0).find("collapsed"), std::string::npos);
  EXPECT_NE(collapse(-1e-9, 1e-9, 0.0).find("collapsed"), std::string::npos);
  const double subnormal = std::numeric_limits<double>::denorm_min() * 16;
  EXPECT_NE(collapse(subnormal, subnormal, 0.0).find("collapsed"), std::string::npos);
}

TEST(StepCollapse, FiresOnNonFiniteSteps) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(collapse(nan, 1e-9, 0.0).find("not finite"), std::string::npos);
  EXPECT_NE(collapse(inf, 1e-9, 0.0).find("not finite"), std::string::npos);
  EXPECT_NE(collapse(inf, inf, 0.0).find("not finite"), std::string::npos);
  EXPECT_NE(collapse(1e-9, nan, 0.0), "");
}

// t + dt == t: the clock stands still and the run would never reach its end time.
TEST(StepCollapse, FiresWhenTheStepCannotAdvanceTheClock) {
  EXPECT_NE(collapse(1e-20, 1e-20, 1.0).find("too small to advance the clock"), std::string::npos);
  EXPECT_EQ(collapse(1e-15, 1e-15, 1.0), "");
}

// A cold gas at rest has no sound speed: its first stable step is infinite, and a run of it would
// take one step of any length. The simulation refuses to start instead.
TEST(StepCollapse, AnInfiniteFirstStepIsRefusedAtTheStart) {
  const Config cfg = test::deckFromText(R"(problem: cold-gas
dimension: 1
end_time: 1 us
bodies:
  gas:
    material: {density: 1 kg/m^3, eos: {type: ideal-gas, gamma: 1.4}}
    resolution: 1 mm
    box: {min: [0], max: [10 mm]}
)");
  Simulation<1> sim = buildSimulation<1>(cfg);
  try {
    sim.initialise();
    FAIL() << "expected InstabilityError";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}
