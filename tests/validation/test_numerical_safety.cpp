// Numerical safety: a state that leaves the model's domain stops the run with gs::NumericalError,
// and the message names the step, the bead and the quantity.

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "dem/stepper.hpp"

namespace gs::validation {
namespace {

constexpr double kRadius = 3e-4, kL = 2e-3;

dem::DemState box_with_walls(double dt) {
  dem::DemState s;
  s.settings.dt = dt;
  s.box = dem::PeriodicBox(kL, kL);
  s.walls[dem::bottom].y = 0;
  s.walls[dem::top].y = 2e-3;
  return s;
}

/// Runs and returns the NumericalError's message (fails the test if none is thrown).
std::string numerical_error_of(dem::DemState& s, std::int64_t steps) {
  try {
    dem::Stepper(s, 1).run(steps);
  } catch (const NumericalError& e) {
    std::cout << "[message] " << e.what() << std::endl;
    return e.what();
  }
  ADD_FAILURE() << "no NumericalError was thrown";
  return "";
}

::testing::AssertionResult mentions(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not mention \"" << part << "\"";
}

TEST(NumericalSafety, TimeStepFarTooLargeStopsAtTheFirstStep) {
  // 1 m/s towards each other with dt = 5e-5 s (the contact lasts 2e-6 s): each bead moves 50 um
  // in the first step, more than half the overlap range it may cross in one (0.5 x 0.1 R), so
  // the step is refused before the beads can overlap by ~90 um or pass through each other.
  dem::DemState s = box_with_walls(5e-5);
  s.particles.add(10, kRadius, s.material.density, Vec3(0.7e-3, 1e-3, 1e-3), Vec3(1, 0, 0));
  s.particles.add(11, kRadius, s.material.density, Vec3(1.31e-3, 1e-3, 1e-3), Vec3(-1, 0, 0));
  const std::string m = numerical_error_of(s, 10);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 0 (id 10)"));
  EXPECT_TRUE(mentions(m, "displacement in one step"));
  EXPECT_TRUE(mentions(m, "time step"));
}

TEST(NumericalSafety, BeadsPlacedDeeplyOverlappingStopAtTheFirstStep) {
  dem::DemState s = box_with_walls(8e-8);
  s.particles.add(0, kRadius, s.material.density, Vec3(0.7e-3, 1e-3, 1e-3));
  s.particles.add(1, kRadius, s.material.density, Vec3(1.0e-3, 1e-3, 1e-3));  // overlap R
  const std::string m = numerical_error_of(s, 10);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 0 (id 0)"));
  EXPECT_TRUE(mentions(m, "overlap with bead 1 (id 1)"));
  EXPECT_EQ(s.step, 0);
}

TEST(NumericalSafety, BeadDrivenThroughTheWallStopsAtTheFirstStep) {
  // 5 m/s into the floor with dt = 2e-5 s: 100 um in one step, refused as too long a step.
  dem::DemState s = box_with_walls(2e-5);
  s.particles.add(3, kRadius, s.material.density, Vec3(1e-3, kRadius + 1e-6, 1e-3), Vec3(0, -5, 0));
  const std::string m = numerical_error_of(s, 10);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 0 (id 3)"));
  EXPECT_TRUE(mentions(m, "displacement in one step"));
}

TEST(NumericalSafety, WallDrivenIntoABeadStopsOnTheWallOverlap) {
  // The floor rises at 5 m/s with dt = 2e-5 s: 100 um into a bead at rest in one step (a wall's
  // prescribed motion is not a bead's step and is not limited).
  dem::DemState s = box_with_walls(2e-5);
  s.walls[dem::bottom].normal_law = dem::ConstantVelocityLaw{0, 5, 0};
  s.particles.add(3, kRadius, s.material.density, Vec3(1e-3, kRadius + 1e-6, 1e-3));
  const std::string m = numerical_error_of(s, 10);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 0 (id 3)"));
  EXPECT_TRUE(mentions(m, "overlap with the bottom wall"));
}

TEST(NumericalSafety, BeadOutsideTheWallsIsReported) {
  dem::DemState s = box_with_walls(8e-8);
  s.particles.add(0, kRadius, s.material.density, Vec3(1e-3, 1e-3, 1e-3));
  s.particles.add(7, kRadius, s.material.density, Vec3(0.3e-3, -0.5e-3, 0.3e-3));
  const std::string m = numerical_error_of(s, 10);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 1 (id 7)"));
  EXPECT_TRUE(mentions(m, "position.y"));
  EXPECT_TRUE(mentions(m, "below the bottom wall"));

  dem::DemState above = box_with_walls(8e-8);
  above.particles.add(0, kRadius, above.material.density, Vec3(1e-3, 2.5e-3, 1e-3));
  const std::string m2 = numerical_error_of(above, 10);
  EXPECT_TRUE(mentions(m2, "bead 0 (id 0)"));
  EXPECT_TRUE(mentions(m2, "above the top wall"));
}

TEST(NumericalSafety, NonFiniteVelocityIsReported) {
  dem::DemState s = box_with_walls(8e-8);
  s.particles.add(0, kRadius, s.material.density, Vec3(1e-3, 1e-3, 1e-3));
  s.particles.add(1, kRadius, s.material.density, Vec3(0.3e-3, 1e-3, 0.3e-3),
                  Vec3(0, std::numeric_limits<double>::quiet_NaN(), 0));
  const std::string m = numerical_error_of(s, 5);
  EXPECT_TRUE(mentions(m, "step 1 "));
  EXPECT_TRUE(mentions(m, "bead 1 (id 1)"));
  EXPECT_TRUE(mentions(m, "velocity is not finite"));
}

}  // namespace
}  // namespace gs::validation
