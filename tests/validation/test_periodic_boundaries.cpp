// Periodic boundaries in x and z: wrapping with image counts, contacts (and their tangential
// history) kept across a wrap, and contact forces across the seam equal to the same contact in
// the middle of the box.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "dem/stepper.hpp"
#include "support/report.hpp"
#include "support/tolerance.hpp"

namespace gs::validation {
namespace {

// A dyadic box length (2^-9 m): seam and middle positions below are exact multiples of 2^-18 m,
// so the minimum-image separations of the two set-ups are the same doubles.
constexpr double kL = 0x1p-9;
constexpr double kUnit = 0x1p-18;
constexpr double kRadius = 3e-4;

dem::DemState empty_box(double dt = 8e-8) {
  dem::DemState s;
  s.settings.dt = dt;
  s.box = dem::PeriodicBox(kL, kL);
  s.walls[dem::bottom].y = 0;
  s.walls[dem::top].y = kL;
  return s;
}

TEST(PeriodicBoundaries, BeadCrossingXAndZWrapsAndCountsImages) {
  dem::DemState s = empty_box();
  s.material.air_damping = 0;
  const Vec3 x0(kL - 1e-6, 0.5 * kL, 1e-6), v(2.0, 0.0, -1.5);
  s.particles.add(0, kRadius, s.material.density, x0, v);
  dem::Stepper stepper(s, 1);
  // Crosses x = L after ~6 steps and z = 0 after ~8; the list (and the wrap) is rebuilt when the
  // bead has moved skin/2 = 15 um, i.e. after ~75 steps.
  stepper.run(200);
  const auto& p = s.particles;
  EXPECT_GE(p.position[0].x(), 0.0);
  EXPECT_LT(p.position[0].x(), kL);
  EXPECT_GE(p.position[0].z(), 0.0);
  EXPECT_LT(p.position[0].z(), kL);
  EXPECT_EQ(p.image[0], dem::Vec3i(1, 0, -1));
  EXPECT_GE(s.rebuild_count, 2);
  // Unwrapped, the bead moved in a straight line.
  const Vec3 unwrapped = p.position[0] + kL * p.image[0].cast<double>();
  const Vec3 expected = x0 + v * s.time;
  EXPECT_LT((unwrapped - expected).norm(), 1e-15) << unwrapped.transpose();
}

/// Two overlapping beads along x whose separation is -157 kUnit (overlap ~1.1 um), with spins
/// and an oblique relative velocity; `shift` moves both, `across_x`/`across_z` put the pair
/// across the x or z seam.
dem::DemState seam_pair(bool across_x, bool across_z) {
  dem::DemState s = empty_box();
  const double base_x = across_x ? 32 * kUnit : 0.5 * kL;
  const double base_z = across_z ? 16 * kUnit : 0.5 * kL;
  const double y = 0.5 * kL;
  // Bead 1 at the base, bead 0 157 units to its left in x and 40 units below in z.
  Vec3 x1(base_x, y, base_z);
  Vec3 x0(base_x - 157 * kUnit, y, base_z - 40 * kUnit);
  if (x0.x() < 0) x0.x() += kL;  // exact: both are multiples of kUnit below 2^-9
  if (x0.z() < 0) x0.z() += kL;
  s.particles.add(0, kRadius, s.material.density, x0, Vec3(0.1, 0.02, -0.03), Vec3(5, -2, 1));
  s.particles.add(1, kRadius, s.material.density, x1, Vec3(-0.1, 0.01, 0.04), Vec3(-1, 3, 2));
  return s;
}

TEST(PeriodicBoundaries, ContactAcrossTheSeamGivesTheSameForceAsInTheMiddle) {
  dem::DemState middle = seam_pair(false, false);
  dem::Stepper(middle, 1).evaluate_forces();
  ASSERT_GT(middle.particles.force[0].norm(), 0.0);
  for (const auto& [across_x, across_z] :
       {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
    dem::DemState seam = seam_pair(across_x, across_z);
    dem::Stepper(seam, 1).evaluate_forces();
    for (int k = 0; k < 2; ++k) {
      // Bitwise: the minimum-image separation is the same double in both set-ups.
      EXPECT_EQ(std::memcmp(seam.particles.force[k].data(), middle.particles.force[k].data(),
                            sizeof(Vec3)),
                0)
          << "force on bead " << k << " across x " << across_x << " z " << across_z << ": "
          << seam.particles.force[k].transpose() << " vs " << middle.particles.force[k].transpose();
      EXPECT_EQ(std::memcmp(seam.particles.torque[k].data(), middle.particles.torque[k].data(),
                            sizeof(Vec3)),
                0)
          << "torque on bead " << k;
    }
  }
}

/// Two beads colliding along z with friction, while drifting together at 1 m/s in x: bead 0
/// starts 1.6 um before the x seam (`at_seam`) or in the middle of the box, and the skin is
/// small so that the list is rebuilt (and bead 0 wrapped) during the contact.
dem::DemState drifting_collision(bool at_seam) {
  dem::DemState s = empty_box(2e-8);
  s.settings.skin = 2e-7;
  s.material.air_damping = 0;
  const double x0 = at_seam ? kL - 1.6e-6 : 0.5 * kL - 1.6e-6;
  const double gap = 2e-8, y = 0.5 * kL, z = 0.5 * kL;
  s.particles.add(0, kRadius, s.material.density, Vec3(x0, y, z - kRadius - 0.5 * gap),
                  Vec3(1.0, 0, 0.3));
  s.particles.add(1, kRadius, s.material.density, Vec3(x0, y, z + kRadius + 0.5 * gap),
                  Vec3(1.2, 0, -0.3), Vec3(0, 40, 0));
  return s;
}

TEST(PeriodicBoundaries, ContactKeepsItsHistoryThroughAWrap) {
  dem::DemState seam = drifting_collision(true), middle = drifting_collision(false);
  dem::Stepper seam_stepper(seam, 1), middle_stepper(middle, 1);
  bool wrapped_in_contact = false;
  int contact_steps = 0;
  double worst_history = 0, worst_force = 0;
  for (int step = 0; step < 400; ++step) {
    seam_stepper.run(1);
    middle_stepper.run(1);
    ASSERT_EQ(seam.pairs.size(), middle.pairs.size()) << "step " << step;
    if (seam.pairs.size() == 0) break;  // separated beyond the skin after the contact
    ASSERT_EQ(seam.pairs.status[0], middle.pairs.status[0]) << "step " << step;
    if (seam.pairs.status[0] == dem::ContactStatus::open) continue;
    ++contact_steps;
    if (seam.particles.image[0].x() == 1) wrapped_in_contact = true;
    const Vec3& xi_seam = seam.pairs.tangential_displacement[0];
    const Vec3& xi_mid = middle.pairs.tangential_displacement[0];
    ASSERT_GT(xi_mid.norm(), 0.0);
    worst_history = std::max(worst_history, (xi_seam - xi_mid).norm() / xi_mid.norm());
    worst_force =
        std::max(worst_force, (seam.particles.force[0] - middle.particles.force[0]).norm() /
                                  middle.particles.force[0].norm());
  }
  report("periodic_contact_steps", contact_steps);
  report("periodic_wrap_max_rel_diff_history", worst_history);
  report("periodic_wrap_max_rel_diff_force", worst_force);
  EXPECT_GT(contact_steps, 20);
  EXPECT_TRUE(wrapped_in_contact) << "bead 0 was not wrapped during the contact";
  EXPECT_EQ(seam.particles.image[0].x(), 1);
  EXPECT_EQ(seam.particles.image[1].x(), 1);
  EXPECT_LT(worst_history, 1e-11);
  EXPECT_LT(worst_force, 1e-11);
}

}  // namespace
}  // namespace gs::validation
