// When the stepper rebuilds its thin contact list (dem/stepper.cpp, run_model): it sums the beads'
// steps as a bound on how far they have moved since the list's build, measures the displacements
// only when that bound reaches half the contact margin, and rebuilds when the measured one does.
// A rebuild changes no bit, so a run whose candidates are built at every step is the reference.

#include <gtest/gtest.h>

#include "dem/stepper.hpp"
#include "packing_fixture.hpp"

namespace gs::dem {
namespace {

using testing::overlapping_packing;
using testing::scale_bead;

/// One bead alone between the walls, coasting along x at a speed that takes it `steps_per_half`
/// steps to move half the contact margin (no air damping: its speed stays exactly the same).
DemState coasting_bead(double steps_per_half) {
  DemState s;
  s.box = PeriodicBox(4e-3, 4e-3);
  s.walls[bottom].y = 0;
  s.walls[top].y = 4e-3;
  s.material.air_damping = 0;
  const Real speed = 0.5 * s.settings.contact_margin() / (steps_per_half * s.settings.dt);
  s.particles.add(0, 3e-4, s.material.density, Vec3(1e-3, 2e-3, 1e-3), Vec3(speed, 0, 0));
  return s;
}

TEST(ThinListRebuilds, ACoastingBeadIsMeasuredOnlyOnceItsStepsSumToHalfTheMargin) {
  // 10.5 steps to half the margin: the summed steps pass it at step 11, and so does the
  // bead's true displacement, so that the first measure rebuilds; the next falls at step 22.
  for (const std::int64_t steps : {10, 11, 21, 22}) {
    SCOPED_TRACE(steps);
    DemState s = coasting_bead(10.5);
    Stepper stepper(s, 1);
    stepper.run(0);  // the first forces
    const std::int64_t before = stepper.timers().candidate_rebuilds;
    stepper.run(steps);
    // The run's start builds the candidates once.
    EXPECT_EQ(stepper.timers().candidate_rebuilds - before - 1, steps / 11);
    EXPECT_EQ(stepper.timers().displacement_measures, steps / 11);
  }
}

TEST(ThinListRebuilds, ASlowBeadReadsNoPositionsOfTheBuild) {
  // 1000 steps to half the margin: 900 steps sum to 0.9 of it, and nothing is measured.
  DemState s = coasting_bead(1000);
  Stepper stepper(s, 1);
  stepper.run(0);
  const std::int64_t before = stepper.timers().candidate_rebuilds;
  stepper.run(900);
  EXPECT_EQ(stepper.timers().displacement_measures, 0);
  EXPECT_EQ(stepper.timers().candidate_rebuilds, before + 1);
}

/// The fixture's packing with its beads shrunk back by 3.5 % (their overlaps from 4 % of a
/// radius to about 0.5 %), so that they push each other apart gently, and moving at up to
/// `speed` [m/s] in each axis.
DemState moving_packing(double speed) {
  DemState s = overlapping_packing();
  Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    scale_bead(p, k, 1 / 1.035);
    p.velocity[k] *= speed / 0.5e-3;
  }
  return s;
}

TEST(ThinListRebuilds, OneRunGivesTheBitsOfCandidatesBuiltAtEveryStep) {
  // Beads moving at up to 0.05 m/s: over 600 steps the fastest crosses half the margin several
  // times. A run of one step builds its candidates afresh.
  const std::int64_t steps = 600;
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    DemState one = moving_packing(0.05), each = moving_packing(0.05);
    Stepper long_run(one, threads);
    long_run.run(steps);
    // Two builds before the first step: the first forces' and the run's.
    const std::int64_t in_run = long_run.timers().candidate_rebuilds - 2;
    EXPECT_GE(in_run, 3) << "the bound never asked for a rebuild";
    // Every rebuild in the run follows a measure; not every measure finds one due.
    EXPECT_GE(long_run.timers().displacement_measures, in_run);
    EXPECT_LT(long_run.timers().displacement_measures, steps / 4);
    Stepper short_runs(each, threads);
    for (std::int64_t k = 0; k < steps; ++k) short_runs.run(1);
    ASSERT_EQ(one.step, each.step);
    for (std::size_t k = 0; k < one.particles.size(); ++k) {
      ASSERT_EQ(one.particles.position[k], each.particles.position[k]) << "bead " << k;
      ASSERT_EQ(one.particles.velocity[k], each.particles.velocity[k]) << "bead " << k;
      ASSERT_EQ(one.particles.angular_velocity[k], each.particles.angular_velocity[k]);
    }
    ASSERT_EQ(one.pairs.tangential_displacement, each.pairs.tangential_displacement);
  }
}

}  // namespace
}  // namespace gs::dem
