// Wall motion laws (src/dem/walls/motion_law) and the wall update (wall_motion).

#include <gtest/gtest.h>

#include <cmath>

#include "dem/walls/motion_law.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::dem {
namespace {

TEST(MotionLaw, RampInterpolatesAndHoldsOutside) {
  const RampLaw ramp{{1.0, 2.0, 4.0}, {0.0, 1.0, -1.0}};
  EXPECT_EQ(prescribed_position(ramp, 0.0, 9.0), 0.0);
  EXPECT_EQ(prescribed_position(ramp, 1.0, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(prescribed_position(ramp, 1.25, 9.0), 0.25);
  EXPECT_DOUBLE_EQ(prescribed_position(ramp, 2.0, 9.0), 1.0);
  EXPECT_DOUBLE_EQ(prescribed_position(ramp, 3.0, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(prescribed_position(ramp, 3.5, 9.0), -0.5);
  EXPECT_EQ(prescribed_position(ramp, 10.0, 9.0), -1.0);
}

TEST(MotionLaw, SineAndConstantVelocity) {
  const SineLaw sine{1e-3, 2e-6, 2 * 3.14159, 0.5, 0.3};
  for (double t : {0.5, 0.7, 1.9}) {
    EXPECT_DOUBLE_EQ(prescribed_position(sine, t, 0.0),
                     1e-3 + 2e-6 * std::sin(2 * 3.14159 * (t - 0.5) + 0.3));
  }
  const ConstantVelocityLaw cv{0.01, -0.2, 1.0};
  EXPECT_DOUBLE_EQ(prescribed_position(cv, 3.0, 0.0), 0.01 - 0.4);
}

TEST(MotionLaw, TriangleGoesOutBackAndReturns) {
  const TriangleLaw tr{0.5, 2.0, 0.25, 1.0};  // start, velocity, leg time, t0
  auto x = [&](double t) { return prescribed_position(tr, t, 99.0); };
  EXPECT_EQ(x(0.0), 0.5);                  // before t0
  EXPECT_DOUBLE_EQ(x(1.125), 0.5 + 0.25);  // half the first leg
  EXPECT_DOUBLE_EQ(x(1.25), 0.5 + 0.5);    // peak +v T
  EXPECT_DOUBLE_EQ(x(1.5), 0.5);           // back through the start
  EXPECT_DOUBLE_EQ(x(1.75), 0.5 - 0.5);    // trough -v T
  EXPECT_DOUBLE_EQ(x(1.875), 0.5 - 0.25);
  EXPECT_DOUBLE_EQ(x(2.0), 0.5);  // end of the cycle
  EXPECT_EQ(x(5.0), 0.5);         // rests at the start
}

TEST(MotionLaw, FixedAndServoKeepTheCurrentPosition) {
  EXPECT_EQ(prescribed_position(FixedLaw{}, 3.0, 0.7), 0.7);
  EXPECT_EQ(prescribed_position(ServoLaw{}, 3.0, 0.7), 0.7);
  EXPECT_FALSE(is_prescribed(FixedLaw{}));
  EXPECT_FALSE(is_prescribed(ServoLaw{}));
  EXPECT_TRUE(is_prescribed(SineLaw{}));
}

TEST(WallMotion, PrescribedWallTakesTheExactPositionAndTheMeanVelocity) {
  Wall w;
  w.y = 0.01;
  w.normal_law = ConstantVelocityLaw{0.01, -0.5, 0.0};
  advance_wall(w, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(w.y, 0.01 - 0.5e-3);
  EXPECT_DOUBLE_EQ(w.velocity_y, -0.5);
  w.normal_law = FixedLaw{};
  advance_wall(w, 1e-3, 1e-3);
  EXPECT_EQ(w.velocity_y, 0.0);  // a stopped wall keeps no velocity for the damping
}

TEST(WallMotion, ServoApproachesFreelyThenFollowsTheRelativeError) {
  const PeriodicBox box(1e-2, 1e-2);  // area 1e-4 m^2
  Wall top;
  ServoLaw servo;
  servo.target_stress = 1e5;
  servo.max_speed = 2.0;
  servo.gain_p = 0.1;
  top.normal_law = servo;
  update_servo(top, 1 /* top */, box, 1e-7);
  EXPECT_EQ(top.velocity_y, -2.0);  // no contact: full speed, into the sample (-y)
  top.contacts = 3;
  top.force = Vec3(0, 5.0, 0);  // beads push the top wall up: 5 N / 1e-4 m^2 = 50 kPa
  EXPECT_DOUBLE_EQ(wall_normal_stress(top, 1 /* top */, box), 5e4);
  update_servo(top, 1 /* top */, box, 1e-7);
  EXPECT_DOUBLE_EQ(top.velocity_y, -2.0 * 0.1 * 0.5);
  top.force = Vec3(0, 30.0, 0);  // 300 kPa: error -2, wall backs off
  update_servo(top, 1 /* top */, box, 1e-7);
  EXPECT_DOUBLE_EQ(top.velocity_y, 2.0 * 0.1 * 2.0);
}

}  // namespace
}  // namespace gs::dem
