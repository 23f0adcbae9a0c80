// Incremental recomputation on a real (tiny) campaign: exactly the nodes whose keys changed run.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/stages/state_files.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

TEST(Incremental, OnlyChangedNodesRerun) {
  const std::string cache = test::fresh_dir("incremental") + "/cache";
  json doc = test::tiny_workflow();

  test::Recorder first;
  const RunReport r1 = test::run_in_process(doc, cache, first);
  ASSERT_TRUE(first.failed.empty()) << first.failed.front();
  ASSERT_TRUE(r1.complete());
  EXPECT_EQ(r1.count(NodeOutcome::ran), 33);
  // The limiter: never more DEM states alive than tokens, tokens x stepper threads <= threads.
  EXPECT_LE(r1.peak_dem_states, r1.dem_states);
  EXPECT_LE(r1.dem_states * r1.stepper_threads, r1.threads);

  test::Recorder second;
  const RunReport r2 = test::run_in_process(doc, cache, second);
  EXPECT_TRUE(second.ran.empty());
  EXPECT_EQ(r2.count(NodeOutcome::cached), 33);

  // Analysis-only change: the peak threshold feeds peaks, mode shapes, modes, layer statistics,
  // collapse.
  doc["analysis"]["peaks"]["min_relative_prominence"] = 0.2;
  test::Recorder third;
  const RunReport r3 = test::run_in_process(doc, cache, third);
  const std::set<std::string> analysis_only = {"peaks/main/s3/100kPa/A=2e-07/mu=0.22",
                                               "peaks/main/s3/100kPa/A=2e-06/mu=0.22",
                                               "peaks/main/s3/400kPa/A=2e-07/mu=0.22",
                                               "peaks/main/s3/400kPa/A=2e-06/mu=0.22",
                                               "modes/main/s3/100kPa/mu=0.22",
                                               "modes/main/s3/400kPa/mu=0.22",
                                               "layer/main/s3/100kPa/mu=0.22",
                                               "layer/main/s3/400kPa/mu=0.22",
                                               "resonance-modulus/main/s3/100kPa/mu=0.22",
                                               "resonance-modulus/main/s3/400kPa/mu=0.22",
                                               "mode-shapes/main/s3/100kPa/A=2e-07/mu=0.22",
                                               "mode-shapes/main/s3/100kPa/A=2e-06/mu=0.22",
                                               "mode-shapes/main/s3/400kPa/A=2e-07/mu=0.22",
                                               "mode-shapes/main/s3/400kPa/A=2e-06/mu=0.22",
                                               "collapse/s3/mu=0.22"};
  EXPECT_EQ(third.ran, analysis_only);
  EXPECT_EQ(r3.count(NodeOutcome::cached), 33 - 15);
  for (const NodeSpec& n : expand(parse_workflow(doc)).nodes)
    if (third.ran.count(n.label)) {
      EXPECT_FALSE(n.dem()) << n.label;
    }

  // One amplitude changed: that sweep at both stresses, and what depends on it.
  doc["sweeps"][0]["amplitudes"] = {2e-7, 3e-6};
  test::Recorder fourth;
  test::run_in_process(doc, cache, fourth);
  std::set<std::string> expected;
  for (const char* s : {"100kPa", "400kPa"}) {
    for (const char* kind : {"sweep", "spectrum", "peaks", "mode-shapes"})
      expected.insert(std::string(kind) + "/main/s3/" + s + "/A=3e-06/mu=0.22");
    expected.insert(std::string("modes/main/s3/") + s + "/mu=0.22");
    expected.insert(std::string("layer/main/s3/") + s + "/mu=0.22");
    expected.insert(std::string("resonance-modulus/main/s3/") + s + "/mu=0.22");
  }
  expected.insert("collapse/s3/mu=0.22");
  EXPECT_EQ(fourth.ran, expected);
}

TEST(Incremental, TheLongestChainOfDemWorkStartsFirst) {
  // One DEM state at a time: the sweeps wait for it together once the sample is prepared, and
  // the longer one, though listed second, goes first.
  const std::string cache = test::fresh_dir("longest-first") + "/cache";
  json doc = test::one_stress_workflow(2);
  doc["sweeps"][0]["name"] = "short";
  doc["sweeps"][0]["amplitudes"] = {2e-7};
  json long_sweep = doc["sweeps"][0];
  long_sweep["name"] = "long";
  long_sweep["frequencies"]["count"] = 6;
  doc["sweeps"].push_back(long_sweep);
  test::Recorder recorder;
  const RunReport r = test::run_in_process(doc, cache, recorder, 1);
  ASSERT_TRUE(recorder.failed.empty()) << recorder.failed.front();
  ASSERT_TRUE(r.complete());
  std::vector<std::string> sweeps;
  for (const std::string& label : recorder.dem_start_order)
    if (label.rfind("sweep/", 0) == 0) sweeps.push_back(label);
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].rfind("sweep/long/", 0), 0u) << sweeps[0];
  EXPECT_EQ(sweeps[1].rfind("sweep/short/", 0), 0u) << sweeps[1];
}

TEST(Incremental, CorruptEntryIsReportedAndRecomputed) {
  const std::string cache = test::fresh_dir("corrupt") + "/cache";
  json doc = test::tiny_workflow();
  doc["sweeps"][0]["amplitudes"] = {2e-7};
  doc["samples"]["stresses"] = {1e5};
  doc["cycles"]["enabled"] = false;
  test::Recorder first;
  ASSERT_TRUE(test::run_in_process(doc, cache, first).complete());

  const Campaign c = expand(parse_workflow(doc));
  const NodeSpec& spectrum = c.nodes[c.find("spectrum/main/s3/100kPa/A=2e-07/mu=0.22")];
  const NodeSpec& prep = c.nodes[c.find("preparation/s3/100kPa")];
  CacheStore store(cache);
  const Artifact before = load_entry_artifact(store, spectrum.key);
  const std::string data = store.entry_dir(spectrum.key) + "/data.h5";
  const std::string original = test::read_file(data);
  {  // one flipped bit in the middle of the file
    std::fstream f(data, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(original.size() / 2));
    f.put(char(original[original.size() / 2] ^ 0x10));
  }
  // A truncated state file: the preparation is recomputed too (and nothing downstream changes
  // key, so nothing else runs).
  const std::string state = store.entry_dir(prep.key) + "/state.h5";
  std::filesystem::resize_file(state, std::filesystem::file_size(state) - 100);

  test::Recorder second;
  ASSERT_TRUE(test::run_in_process(doc, cache, second).complete());
  EXPECT_EQ(second.ran, (std::set<std::string>{spectrum.label, prep.label}));
  ASSERT_EQ(second.warnings.size(), 2u);
  for (const std::string& w : second.warnings)
    EXPECT_NE(w.find("is corrupt"), std::string::npos) << w;
  // The recomputed entry is valid again, and the recomputed spectrum is the same result.
  CacheStore fresh(cache);
  EXPECT_EQ(fresh.check(spectrum.key).state, CacheStore::State::valid);
  EXPECT_EQ(fresh.check(prep.key).state, CacheStore::State::valid);
  EXPECT_EQ(load_entry_artifact(fresh, spectrum.key).table("spectrum").columns,
            before.table("spectrum").columns);
}

}  // namespace
}  // namespace gs::pipeline
