// Confinement through the pipeline: a sweep whose bottom wall cannot hold the confining stress
// has its steps flagged, counted and left out of the peak search; with the default boundary the
// same drive keeps every step confined.

#include <gtest/gtest.h>

#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/cache_store.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using json = nlohmann::json;

Artifact entry(const std::string& cache, const Campaign& c, const std::string& label) {
  const std::size_t k = c.find(label);
  EXPECT_NE(k, Campaign::npos) << label;
  return load_entry_artifact(CacheStore(cache), c.nodes[k].key);
}

/// The tiny campaign at one stress with a drive strain near 1e-5, which compacts its loose sample
/// (6 ms of preparation); `boundary` replaces the sweep's default.
json strong_drive(const json& boundary) {
  json doc = test::tiny_workflow();
  doc["samples"]["stresses"] = {1e5};
  doc["cycles"]["enabled"] = false;
  json& sweep = doc["sweeps"][0];
  sweep["amplitudes"] = {5e-8};
  sweep["frequencies"] = {{"from", 1.2e5}, {"to", 4.2e5}, {"count", 8}};
  if (!boundary.is_null()) sweep["boundary"] = boundary;
  return doc;
}

TEST(Confinement, WeakServoIsFlaggedAndItsStepsLeftOutOfThePeaks) {
  const std::string cache = test::fresh_dir("confinement-weak") + "/cache";
  const json doc =
      strong_drive({{"kind", "reference_servo"}, {"reference_servo", {{"gain_p", 1e-5}}}});
  test::Recorder rec;
  ASSERT_TRUE(test::run_in_process(doc, cache, rec).complete());
  ASSERT_TRUE(rec.failed.empty()) << rec.failed.front();
  const Campaign c = expand(parse_workflow(doc));
  const std::string where = "main/s3/100kPa/A=5e-08/mu=0.22";
  const Artifact sweep = entry(cache, c, "sweep/" + where);
  const std::int64_t unconfined = sweep.summary.at("unconfined_steps");
  ASSERT_GT(unconfined, 0) << "a servo of k_p = 1e-5 cannot follow the drive's compaction";
  // The run said so.
  bool warned = false;
  for (const std::string& w : rec.warnings)
    warned |= w.find("lost their confinement") != std::string::npos;
  EXPECT_TRUE(warned);
  // The spectrum flags exactly those steps, and the peaks name them as left out.
  const Artifact spectrum = entry(cache, c, "spectrum/" + where);
  const ColumnTable& t = spectrum.table("spectrum");
  const auto& confined = t.column("confined");
  const auto& omega = t.column("omega");
  const auto& mean = t.column("bottom_mean_stress");
  std::vector<double> flagged;
  for (std::size_t k = 0; k < confined.size(); ++k) {
    EXPECT_EQ(confined[k] != 0, std::abs(mean[k] - 1e5) <= 0.02 * 1e5) << "omega " << omega[k];
    if (confined[k] == 0) flagged.push_back(omega[k]);
  }
  EXPECT_EQ(std::int64_t(flagged.size()), unconfined);
  const Artifact peaks = entry(cache, c, "peaks/" + where);
  EXPECT_EQ(peaks.summary.at("excluded_unconfined_omegas").get<std::vector<double>>(), flagged);
  if (peaks.has_table("peaks")) {
    for (double w : peaks.table("peaks").column("grid_omega"))
      EXPECT_EQ(std::count(flagged.begin(), flagged.end(), w), 0) << "peak on a flagged step";
  }

  // Asked to, the analysis keeps them (and says so), without rerunning the sweep.
  json keep = doc;
  keep["analysis"]["peaks"]["include_unconfined"] = true;
  test::Recorder again;
  test::run_in_process(keep, cache, again);
  EXPECT_EQ(again.ran.count("sweep/" + where), 0u);
  const Artifact kept = entry(cache, expand(parse_workflow(keep)), "peaks/" + where);
  EXPECT_TRUE(kept.summary.at("excluded_unconfined_omegas").empty());
}

TEST(Confinement, DefaultBoundaryHoldsTheStressUnderTheSameDrive) {
  const std::string cache = test::fresh_dir("confinement-default") + "/cache";
  const json doc = strong_drive(nullptr);
  test::Recorder rec;
  ASSERT_TRUE(test::run_in_process(doc, cache, rec).complete());
  const Campaign c = expand(parse_workflow(doc));
  const Artifact sweep = entry(cache, c, "sweep/main/s3/100kPa/A=5e-08/mu=0.22");
  EXPECT_EQ(sweep.summary.at("unconfined_steps").get<std::int64_t>(), 0);
  EXPECT_EQ(sweep.summary.at("boundary"), "period_servo");
}

}  // namespace
}  // namespace gs::pipeline
