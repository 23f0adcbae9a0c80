// The AC step record has one stored form, the sweep's cache artifact: a step and a whole sweep
// come back bit for bit, NaN payloads, -0 and denormals included.

#include <gtest/gtest.h>

#include "pipeline/stages/sweep_records.hpp"
#include "pipeline/store/artifact.hpp"
#include "record_fixtures.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using protocols::AcStepRecord;
using protocols::testing::ac_step_record;
using protocols::testing::same_bits;

constexpr std::vector<Real> AcStepRecord::*kSeries[] = {
    &AcStepRecord::time,           &AcStepRecord::layer_height,  &AcStepRecord::coordination,
    &AcStepRecord::slipping_ratio, &AcStepRecord::layer_kinetic, &AcStepRecord::total_kinetic,
    &AcStepRecord::bottom_y,       &AcStepRecord::top_y,         &AcStepRecord::bottom_stress,
    &AcStepRecord::top_stress};

void expect_same(const AcStepRecord& in, const AcStepRecord& out) {
  for (auto m : {&AcStepRecord::omega, &AcStepRecord::amplitude, &AcStepRecord::drive_strain,
                 &AcStepRecord::start_time, &AcStepRecord::mean_height, &AcStepRecord::layer_mass,
                 &AcStepRecord::sample_mass})
    EXPECT_TRUE(same_bits(in.*m, out.*m));
  EXPECT_EQ(in.periods, out.periods);
  EXPECT_EQ(in.averaging_periods, out.averaging_periods);
  EXPECT_EQ(in.samples_per_period, out.samples_per_period);
  EXPECT_EQ(in.layer_beads, out.layer_beads);
  for (auto m : kSeries) EXPECT_TRUE(same_bits(in.*m, out.*m));
  ASSERT_EQ(in.slab_y.size(), out.slab_y.size());
  for (std::size_t s = 0; s < in.slab_y.size(); ++s)
    EXPECT_TRUE(same_bits(in.slab_y[s], out.slab_y[s]));
}

TEST(SweepRecords, AStepComesBackBitwiseFromItsArtifactFile) {
  const std::string dir = test::fresh_dir("sweep_records_step");
  for (auto [samples, slabs] :
       {std::pair<std::size_t, std::size_t>{5, 3}, {0, 0}, {4, 0}, {0, 2}}) {
    const AcStepRecord in = ac_step_record(samples, slabs);
    write_artifact_file(dir + "/step.h5", step_artifact(in));
    const AcStepRecord out = step_from_artifact(read_artifact_file(dir + "/step.h5"));
    expect_same(in, out);
    EXPECT_TRUE(same_bits(in.wall_seconds, out.wall_seconds));
  }
}

TEST(SweepRecords, EveryStepOfASweepComesBackBitwise) {
  const std::string dir = test::fresh_dir("sweep_records_sweep");
  std::vector<AcStepRecord> steps = {ac_step_record(5, 2), ac_step_record(7, 2)};
  steps[1].omega = 1.3e5;
  write_artifact_file(dir + "/sweep.h5", sweep_artifact(steps, {{"stress", 1e5}}));
  const Artifact a = read_artifact_file(dir + "/sweep.h5");
  ASSERT_EQ(sweep_step_count(a), 2u);
  for (std::size_t k = 0; k < steps.size(); ++k) expect_same(steps[k], sweep_step(a, k));
}

}  // namespace
}  // namespace gs::pipeline
