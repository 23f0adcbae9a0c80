// Constant directional torque (CDT) rolling resistance on a bead resting on the bottom wall under
// gravity (paper Eq. 7; src/dem/contact/rolling_cdt.hpp). Friction is off, so the only torque is
// the rolling one and the spin about a horizontal axis must fall at the constant rate
//     d omega / dt = -mu_r F_n,el R / I
// (the lever of a wall contact is the bead's radius, as in LIGGGHTS 3.8; ARCHITECTURE.md,
// "Bead-wall rolling lever"),
// F_n,el = 4/3 Y* sqrt(R) delta^(3/2) with the wall of the bead material (Y* = Y/(2(1-nu^2)),
// R* = R), which equals m g at the static overlap used here.

#include <gtest/gtest.h>

#include <cmath>

#include "dem/stepper.hpp"
#include "support/impact_rig.hpp"
#include "support/report.hpp"
#include "support/tolerance.hpp"

namespace gs::validation {
namespace {

constexpr double kRadius = 3e-4, kGravity = 9.81, kDt = 8e-8;

struct RestingBead {
  dem::DemState state;
  double overlap, rate;  ///< static overlap [m], closed-form spin deceleration [rad/s^2]
};

/// The paper's glass bead placed at the static overlap of its weight, with spin w0.
RestingBead resting_bead(const Vec3& w0, double rolling_friction) {
  dem::Material mat;  // paper glass
  mat.friction = 0;
  mat.rolling_friction = rolling_friction;
  const double m = sphere_mass(kRadius, mat.density);
  const double y_eff = effective_youngs_same_material(mat.youngs_modulus, mat.poisson_ratio);
  // m g = 4/3 Y* sqrt(R) delta^(3/2)
  const double overlap = std::pow(m * kGravity / (4.0 / 3.0 * y_eff * std::sqrt(kRadius)), 2.0 / 3);
  RestingBead out;
  out.overlap = overlap;
  const double f_el = 4.0 / 3.0 * y_eff * std::sqrt(kRadius) * std::pow(overlap, 1.5);
  out.rate = rolling_friction * f_el * kRadius / sphere_inertia(kRadius, mat.density);
  out.state = sphere_above_floor(mat, {kRadius, mat.density, Vec3::Zero(), w0}, -overlap, kDt);
  out.state.settings.gravity = Vec3(0, -kGravity, 0);
  return out;
}

TEST(RollingResistance, SpinDeceleratesAtTheCdtRate) {
  const double w0 = 1.0;  // [rad/s] about z, a horizontal axis: pure rolling spin
  RestingBead bead = resting_bead(Vec3(0, 0, w0), 0.01);
  dem::Stepper stepper(bead.state, 1);
  const std::int64_t steps = 10000;  // 0.8 ms, stops after w0 / rate = 1.2 ms
  ASSERT_LT(bead.rate * steps * kDt, w0);
  stepper.run(steps);
  const auto& p = bead.state.particles;
  const double measured_rate = (w0 - p.angular_velocity[0].z()) / (steps * kDt);
  report("rolling_rate_closed_form_rad_per_s2", bead.rate);
  report("rolling_rel_err_rate", relative_error(measured_rate, bead.rate));
  EXPECT_TRUE(near_relative("spin deceleration", measured_rate, bead.rate, 1e-6));
  EXPECT_EQ(p.angular_velocity[0].x(), 0.0);
  EXPECT_EQ(p.angular_velocity[0].y(), 0.0);
  // The bead stays at its static overlap (no friction, so no translation either).
  EXPECT_TRUE(near_relative("overlap", floor_overlap(bead.state), bead.overlap, 1e-6));
  EXPECT_LT(p.velocity[0].norm(), 1e-9);
}

TEST(RollingResistance, SpinStopsAndThenChattersWithinOneStepOfTorque) {
  // The CDT torque has no elastic part: once the spin has crossed zero it flips sign each step,
  // so |omega| stays within rate * dt (design guide, "Model physics notes").
  RestingBead bead = resting_bead(Vec3(0, 0, 0.2), 0.01);
  dem::Stepper stepper(bead.state, 1);
  const std::int64_t stop_steps = std::int64_t(0.2 / bead.rate / kDt) + 2;
  stepper.run(stop_steps);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    stepper.run(1);
    worst = std::max(worst, std::abs(bead.state.particles.angular_velocity[0].z()));
  }
  report("rolling_chatter_amplitude_over_rate_dt", worst / (bead.rate * kDt));
  EXPECT_LE(worst, bead.rate * kDt * (1 + 1e-6));
}

TEST(RollingResistance, TwistingSpinFeelsNoRollingTorque) {
  // Spin about the contact normal (y): the twisting part of the torque is removed.
  RestingBead bead = resting_bead(Vec3(0, 3.0, 0), 0.01);
  dem::Stepper stepper(bead.state, 1);
  stepper.run(1000);
  EXPECT_EQ(bead.state.particles.angular_velocity[0], Vec3(0, 3.0, 0));
  EXPECT_EQ(bead.state.particles.torque[0], Vec3::Zero());
}

TEST(RollingResistance, MixedSpinTorqueOpposesTheRollingPartOnly) {
  // T = -mu_r F R_l (w - (w.n) n) / |w| (reference CDT: normalised by the full |w|).
  const Vec3 w0(0.6, 0.8, 0.0);  // |w| = 1, rolling part (0.6, 0, 0)
  RestingBead bead = resting_bead(w0, 0.01);
  dem::Stepper stepper(bead.state, 1);
  stepper.evaluate_forces();  // the torque of the initial state, spin exactly w0
  const Vec3 t = bead.state.particles.torque[0];
  const double inertia = sphere_inertia(kRadius, bead.state.material.density);
  EXPECT_EQ(t.y(), 0.0);
  EXPECT_EQ(t.z(), 0.0);
  EXPECT_TRUE(near_relative("torque x", t.x(), -bead.rate * inertia * 0.6, 1e-6));
}

TEST(RollingResistance, TorqueIsExactlyZeroWithoutRollingFriction) {
  const Vec3 w0(0.3, -0.7, 1.1);
  RestingBead bead = resting_bead(w0, 0.0);
  dem::Stepper stepper(bead.state, 1);
  stepper.run(1000);
  EXPECT_EQ(bead.state.particles.torque[0], Vec3::Zero());
  EXPECT_EQ(bead.state.particles.angular_velocity[0], w0);
}

}  // namespace
}  // namespace gs::validation
