// The results files of the `protocol` commands: each command's file reads back exactly, and a
// file of one command is not taken for another's.

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "protocols/results_files.hpp"
#include "record_fixtures.hpp"

namespace gs::protocols {
namespace {

using namespace testing;

void expect_equal(const SampleRecord& a, const SampleRecord& b) {
  EXPECT_EQ(a.to_json().dump(), b.to_json().dump());   // 17 digits: every bit of every double
  EXPECT_TRUE(same_bits(a.stress_top, b.stress_top));  // the NaN payload, which JSON drops
}

StageOutcome outcome(const char* stage, Real height) {
  StageOutcome o{stage_report(), sample_record()};
  o.report.stage = stage;
  o.after.height = height;
  return o;
}

TEST(ResultsFiles, PreparationRoundTrip) {
  ScratchFile f("preparation");
  PreparationResults in;
  in.parameters_json = R"({"beads":1000})";
  in.packing = {780, 220, 0.3 + kDenorm};
  in.packing_wall_seconds = kThird;
  // Stage names out of alphabetical order: the stored order must be the run order.
  in.stages = {outcome("relaxation", 1e-2), outcome("compaction", 1.1e-2),
               outcome("perturbation", kThird)};
  in.sample = sample_record();
  in.extra_relaxation = {outcome("extra_relaxation", 9.9e-3), outcome("extra_relaxation", 9.8e-3)};
  write_results(f.path(), in);
  const PreparationResults out = read_preparation_results(f.path());
  EXPECT_EQ(out.parameters_json, in.parameters_json);
  EXPECT_EQ(out.packing.small, 780);
  EXPECT_TRUE(same_bits(out.packing.packing_fraction, in.packing.packing_fraction));
  EXPECT_TRUE(same_bits(out.packing_wall_seconds, in.packing_wall_seconds));
  ASSERT_EQ(out.stages.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    testing::expect_equal(out.stages[k].report, in.stages[k].report);
    expect_equal(out.stages[k].after, in.stages[k].after);
  }
  expect_equal(out.sample, in.sample);
  ASSERT_EQ(out.extra_relaxation.size(), 2u);
  EXPECT_TRUE(same_bits(out.extra_relaxation[1].after.height, 9.8e-3));
  // The JSON view (`protocol records`) keeps the run order and every digit.
  const nlohmann::json j = results_file_to_json(f.path());
  EXPECT_EQ(j["content"], "protocol prepare");
  EXPECT_EQ(j["parameters"]["beads"], 1000);
  EXPECT_EQ(j["stages"][2]["stage"], "perturbation");
  EXPECT_TRUE(same_bits(j["sample"]["packing_fraction"].get<double>(), in.sample.packing_fraction));
}

TEST(ResultsFiles, ReservedStageNameIsRefused) {
  ScratchFile f("reserved");
  PreparationResults in;
  in.stages = {outcome("sample", 1e-2)};
  EXPECT_THROW(write_results(f.path(), in), InputError);
}

TEST(ResultsFiles, CyclesRoundTrip) {
  ScratchFile f("cycles");
  CycleResults in;
  in.parameters_json = R"({"paper_rate":true})";
  in.compression = cycle_series();
  in.compression.kind = "compression";
  in.shear = cycle_series();
  in.derived = {{"shear_modulus_Pa", 1.5e8 + kThird}, {"bulk_modulus_Pa", kNaN}};
  write_results(f.path(), in);
  const CycleResults out = read_cycle_results(f.path());
  EXPECT_EQ(out.compression.kind, "compression");
  EXPECT_TRUE(same_bits(out.shear.stress, in.shear.stress));
  ASSERT_EQ(out.derived.size(), 2u);
  EXPECT_EQ(out.derived[0].first, "shear_modulus_Pa");  // written order, not alphabetical
  EXPECT_TRUE(same_bits(out.derived[0].second, in.derived[0].second));
  EXPECT_TRUE(same_bits(out.derived[1].second, kNaN));
}

TEST(ResultsFiles, SweepRoundTripAndWrongCommand) {
  ScratchFile f("sweep");
  SweepResults in;
  in.parameters_json = "{}";
  in.steps = {ac_step_record(5, 3), ac_step_record(4, 3)};
  in.steps[1].omega = 2e5;
  in.summary = {{"omega_rad_s", "eps_local"}, {"rad s-1", "1"}, {{1.26e5, 2e5}, {1e-5, kNaN}}};
  write_results(f.path(), in);
  const SweepResults out = read_sweep_results(f.path());
  ASSERT_EQ(out.steps.size(), 2u);
  EXPECT_TRUE(same_bits(out.steps[1].omega, 2e5));
  EXPECT_TRUE(same_bits(out.steps[0].slab_y[2], in.steps[0].slab_y[2]));
  EXPECT_EQ(out.summary.names, in.summary.names);
  EXPECT_EQ(out.summary.units, in.summary.units);
  EXPECT_TRUE(same_bits(out.summary.columns[1], in.summary.columns[1]));
  try {
    read_cycle_results(f.path());
    FAIL() << "a sweep file was read as cycle results";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the results of \"protocol sweep\", expected "
                                         "\"protocol cycles\""),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gs::protocols
