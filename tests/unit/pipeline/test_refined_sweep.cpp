// A sweep on a refined frequency plan, through the workflow engine: its spectrum is made of the
// steps no refinement superseded, by increasing frequency; its cost counts every step driven; a
// fixed plan's cache key does not change; a run killed inside a refinement resumes bitwise.

#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/stages/state_files.hpp"
#include "pipeline/stages/sweep_records.hpp"
#include "pipeline/store/cache_store.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr int kCoarse = 8;

/// One stress, one amplitude, no cycles; the sweep's 8 frequencies are a coarse grid refined
/// around every local maximum (no prominence threshold, a tolerance no cubic meets), once.
nlohmann::json refined_workflow() {
  nlohmann::json doc = test::one_stress_workflow(kCoarse);
  doc["sweeps"][0]["amplitudes"] = {2e-6};
  doc["sweeps"][0]["refinement"] = {{"tolerance", 1e-6},
                                    {"factor", 3},
                                    {"max_levels", 1},
                                    {"half_width", 1},
                                    {"min_relative_prominence", 0.0}};
  return doc;
}

std::size_t sweep_node(const Campaign& c) {
  for (std::size_t k = 0; k < c.nodes.size(); ++k)
    if (c.nodes[k].kind == StageKind::sweep) return k;
  return Campaign::npos;
}

TEST(RefinedSweep, SpectrumKeepsTheUnsupersededStepsAndCostCountsAll) {
  const std::string dir = test::fresh_dir("RefinedSweepSpectrum");
  const nlohmann::json doc = refined_workflow();
  test::Recorder rec;
  const RunReport report = test::run_in_process(doc, dir + "/cache", rec);
  ASSERT_TRUE(report.complete()) << (rec.failed.empty() ? "" : rec.failed.front());

  const Campaign c = expand(parse_workflow(doc));
  const std::size_t s = sweep_node(c);
  ASSERT_NE(s, Campaign::npos);
  CacheStore store(dir + "/cache");
  const Artifact a = load_entry_artifact(store, c.nodes[s].key);
  const nlohmann::json& cost = a.summary.at("cost");
  const auto omegas = a.summary.at("executed_omegas").get<std::vector<double>>();
  const auto levels = a.summary.at("executed_levels").get<std::vector<int>>();
  ASSERT_EQ(omegas.size(), cost.at("executed_steps").get<std::size_t>());
  ASSERT_GT(omegas.size(), std::size_t(kCoarse)) << "no refinement ran";
  for (std::size_t k = 0; k < omegas.size(); ++k) EXPECT_EQ(levels[k], k < kCoarse ? 0 : 1);

  const std::size_t steps = sweep_step_count(a);
  EXPECT_EQ(steps, cost.at("spectrum_steps").get<std::size_t>());
  EXPECT_LT(steps, omegas.size()) << "refined windows supersede coarse steps";
  std::int64_t spectrum_dem_steps = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const protocols::AcStepRecord r = sweep_step(a, k);
    if (k > 0) {
      EXPECT_GT(r.omega, sweep_step(a, k - 1).omega);
    }
    spectrum_dem_steps += r.dem_steps;
  }
  EXPECT_GT(cost.at("dem_steps").get<std::int64_t>(), spectrum_dem_steps);
  EXPECT_DOUBLE_EQ(cost.at("simulated_time").get<double>(),
                   double(cost.at("dem_steps").get<std::int64_t>()) * cost.at("dt").get<double>());
  // The sweep's grid ends the spectrum: the top coarse frequency is never superseded by a window
  // reaching past it.
  EXPECT_EQ(sweep_step(a, steps - 1).omega, omegas[kCoarse - 1]);
}

TEST(RefinedSweep, FixedPlanKeepsItsKey) {
  nlohmann::json doc = test::one_stress_workflow(kCoarse);
  const Campaign fixed = expand(parse_workflow(doc));
  doc["sweeps"][0]["refinement"] = {{"enabled", false}};
  const Campaign off = expand(parse_workflow(doc));
  EXPECT_EQ(fixed.nodes[sweep_node(fixed)].key, off.nodes[sweep_node(off)].key);
  EXPECT_FALSE(fixed.nodes[sweep_node(fixed)].params.contains("refinement"));
  const Campaign refined = expand(parse_workflow(refined_workflow()));
  EXPECT_TRUE(refined.nodes[sweep_node(refined)].params.contains("refinement"));
}

TEST(RefinedSweep, OnsetRefinementChangesTheKeyOnlyWhenOn) {
  nlohmann::json doc = refined_workflow();
  const Campaign plain = expand(parse_workflow(doc));
  doc["sweeps"][0]["refinement"]["onset"] = false;
  const Campaign off = expand(parse_workflow(doc));
  doc["sweeps"][0]["refinement"]["onset"] = true;
  const Campaign on = expand(parse_workflow(doc));
  EXPECT_EQ(plain.nodes[sweep_node(plain)].key, off.nodes[sweep_node(off)].key);
  EXPECT_NE(plain.nodes[sweep_node(plain)].key, on.nodes[sweep_node(on)].key);
  EXPECT_TRUE(on.nodes[sweep_node(on)].params.at("refinement").value("onset", false));
  EXPECT_FALSE(off.nodes[sweep_node(off)].params.at("refinement").contains("onset"));
}

/// True once some partial sweep has written the record of a refinement step.
bool refinement_step_written(const std::string& cache) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(cache + "/partial", ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (fs::exists(it->path() / ("step_" + std::to_string(kCoarse + 1) + ".h5"))) return true;
  return false;
}

TEST(RefinedSweep, KilledInsideARefinementResumesBitwise) {
  const std::string dir = test::fresh_dir("RefinedSweepResume");
  const std::string workflow = test::write_json(dir + "/refined.json", refined_workflow());
  const std::string log = dir + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"run", workflow, "--cache", dir + "/a", "-q"}, log), 0)
      << test::read_file(log);
  ASSERT_EQ(
      test::run_grainsweep({"export", workflow, "--cache", dir + "/a", "--to", dir + "/ea"}, log),
      0);
  const pid_t pid = test::spawn_grainsweep({"run", workflow, "--cache", dir + "/b", "-q"}, log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(test::wait_until(pid, [&] { return refinement_step_written(dir + "/b"); }))
      << "the run ended before its refinement; see " << log;
  ::kill(pid, SIGKILL);
  EXPECT_EQ(test::wait_child(pid), 128 + SIGKILL);
  const std::string resumed = dir + "/resumed.txt";
  ASSERT_EQ(test::run_grainsweep({"run", workflow, "--cache", dir + "/b"}, resumed), 0)
      << test::read_file(resumed);
  EXPECT_NE(test::read_file(resumed).find("(resumed)"), std::string::npos)
      << test::read_file(resumed);
  ASSERT_EQ(
      test::run_grainsweep({"export", workflow, "--cache", dir + "/b", "--to", dir + "/eb"}, log),
      0);
  test::expect_same_exports(dir + "/ea", dir + "/eb");
}

TEST(RefinedSweep, BenchAccuracyComparesTheVariantWithItsReference) {
  const std::string dir = test::fresh_dir("RefinedSweepBenchAccuracy");
  nlohmann::json doc = refined_workflow();
  nlohmann::json reference = doc["sweeps"][0];
  reference.erase("refinement");
  reference["name"] = "tiny";
  reference["frequencies"]["count"] = 3 * kCoarse;
  doc["sweeps"][0]["name"] = "tiny--controlled";
  doc["sweeps"] = {reference, doc["sweeps"][0]};
  doc["analysis"]["peaks"]["min_relative_prominence"] = 0.0;
  const std::string workflow = test::write_json(dir + "/accuracy.json", doc);
  const std::string log = dir + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"bench", "accuracy", workflow, "--cache", dir + "/cache", "--to",
                                  dir + "/out", "--python", "/nonexistent/python"},
                                 log),
            0)
      << test::read_file(log);
  const std::string text = test::read_file(log);
  // The summary line is the last one, in the documented form.
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_EQ(last.rfind("omega1_error=", 0), 0u) << text;
  EXPECT_NE(last.find(" simulated_time_ratio="), std::string::npos) << text;
  // Without matplotlib there is no figure, said, and the tables are still written.
  EXPECT_NE(text.find("no accuracy figure"), std::string::npos) << text;
  const std::string csv = test::read_file(dir + "/out/accuracy.csv");
  EXPECT_EQ(csv.rfind("reference,variant,", 0), 0u) << csv;
  EXPECT_NE(csv.find("\ntiny,controlled,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",local_strain_error,onset_ref_rad_s,onset_rad_s,onset_error,"),
            std::string::npos)
      << csv;
  EXPECT_TRUE(fs::exists(dir + "/out/accuracy.md"));
}

}  // namespace
}  // namespace gs::pipeline
