#include <gtest/gtest.h>

#include <limits>

#include "analysis/mode_tracking.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

Peak peak(double omega, double height = 1e-5) {
  Peak p;
  p.omega = omega;
  p.height = height;
  return p;
}

AmplitudeStep step(double drive, std::vector<double> omegas) {
  AmplitudeStep s;
  s.drive_strain = drive;
  for (double w : omegas) s.peaks.push_back(peak(w, drive * 10));
  return s;
}

TEST(ModeTracking, TwoSofteningModesAreFollowedThroughout) {
  std::vector<AmplitudeStep> steps;
  for (int k = 0; k < 8; ++k) {
    const double soft = 1.0 - 0.02 * k;
    // Peaks listed high-to-low on purpose: ids follow frequency, not input order.
    steps.push_back(step(1e-6 * (k + 1), {1.4e5 * soft, 6e4 * soft}));
  }
  const ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  for (int id = 0; id < 2; ++id) {
    const TrackedMode& m = t.modes[id];
    EXPECT_EQ(m.id, id);
    EXPECT_EQ(m.fate, ModeFate::Continuing);
    EXPECT_FALSE(m.end_step.has_value());
    ASSERT_EQ(m.omega.size(), 8u);
    for (int k = 0; k < 8; ++k) {
      EXPECT_DOUBLE_EQ(m.omega[k], (id == 0 ? 6e4 : 1.4e5) * (1.0 - 0.02 * k));
      EXPECT_EQ(m.steps[k], static_cast<std::size_t>(k));
      EXPECT_DOUBLE_EQ(m.drive_strain[k], 1e-6 * (k + 1));
      EXPECT_DOUBLE_EQ(m.peak_height[k], 1e-5 * (k + 1));
    }
  }
}

TEST(ModeTracking, TwoLowStressModesMerge) {
  // The two low-stress modes soften towards each other and become one peak at step 3.
  const std::vector<AmplitudeStep> steps = {
      step(1e-6, {1.00e5, 1.20e5}), step(2e-6, {0.99e5, 1.17e5}), step(4e-6, {0.985e5, 1.12e5}),
      step(8e-6, {1.05e5}), step(16e-6, {1.03e5})};
  const ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  // |1.05 − 1.12|/1.12 = 0.0625 < |1.05 − 0.985|/0.985 = 0.066: mode 1 takes the merged peak.
  EXPECT_EQ(t.modes[1].fate, ModeFate::Continuing);
  EXPECT_EQ(t.modes[1].omega.back(), 1.03e5);
  EXPECT_EQ(t.modes[0].fate, ModeFate::Merged);
  EXPECT_EQ(t.modes[0].merged_into, 1);
  EXPECT_EQ(t.modes[0].end_step, 3u);
  EXPECT_EQ(t.modes[0].omega.size(), 3u);
}

TEST(ModeTracking, SecondModeVanishesAtHighDrive) {
  const std::vector<AmplitudeStep> steps = {step(1e-5, {1.5e5, 2.2e5}), step(1e-4, {1.45e5, 2.1e5}),
                                            step(1e-3, {1.35e5})};
  const ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  EXPECT_EQ(t.modes[0].fate, ModeFate::Continuing);
  EXPECT_EQ(t.modes[1].fate, ModeFate::Vanished);
  EXPECT_FALSE(t.modes[1].merged_into.has_value());
  EXPECT_EQ(t.modes[1].end_step, 2u);
}

TEST(ModeTracking, GlobalNearestAssignmentResolvesConflicts) {
  // Both modes are nearest to 1.04e5; the closer mode (1.06e5, d = 0.019) wins it and the other
  // (1.00e5) takes 0.95e5 (d = 0.05) instead of being declared merged.
  const std::vector<AmplitudeStep> steps = {step(1e-6, {1.00e5, 1.06e5}),
                                            step(2e-6, {1.04e5, 0.95e5})};
  const ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  EXPECT_EQ(t.modes[0].omega.back(), 0.95e5);
  EXPECT_EQ(t.modes[1].omega.back(), 1.04e5);
  EXPECT_EQ(t.modes[0].fate, ModeFate::Continuing);
  EXPECT_EQ(t.modes[1].fate, ModeFate::Continuing);
}

TEST(ModeTracking, UnmatchedPeaksStartNewModes) {
  const std::vector<AmplitudeStep> steps = {step(1e-6, {1e5}), step(2e-6, {0.99e5, 2e5}),
                                            step(3e-6, {0.98e5, 1.98e5})};
  const ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  EXPECT_EQ(t.modes[1].steps, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(t.modes[1].omega, (std::vector<double>{2e5, 1.98e5}));
}

TEST(ModeTracking, ToleranceIsRespected) {
  // A 15 % jump is beyond the default 10 %: the old mode vanishes, a new one starts.
  const std::vector<AmplitudeStep> steps = {step(1e-6, {1e5}), step(2e-6, {0.85e5})};
  ModeTracking t = track_modes(steps);
  ASSERT_EQ(t.modes.size(), 2u);
  EXPECT_EQ(t.modes[0].fate, ModeFate::Vanished);
  TrackingOptions wide;
  wide.max_relative_shift = 0.2;
  t = track_modes(steps, wide);
  ASSERT_EQ(t.modes.size(), 1u);
  EXPECT_EQ(t.modes[0].omega.size(), 2u);
}

TEST(ModeTracking, RejectsBadInput) {
  EXPECT_THROW(track_modes({}), InputError);
  std::vector<AmplitudeStep> steps = {step(2e-6, {1e5}), step(1e-6, {1e5})};
  EXPECT_THROW(track_modes(steps), InputError);
  steps = {step(1e-6, {1e5}), step(2e-6, {std::numeric_limits<double>::quiet_NaN()})};
  EXPECT_THROW(track_modes(steps), InputError);
  steps = {step(1e-6, {1e5})};
  TrackingOptions o;
  o.max_relative_shift = 0.0;
  EXPECT_THROW(track_modes(steps, o), InputError);
}

}  // namespace
}  // namespace gs::analysis
