// `grainsweep protocol` is a one-sample workflow run through the pipeline: the sample it prepares
// is the workflow's preparation node, and a sweep of that sample file gives the workflow's sweep
// bit for bit.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/hdf5/checkpoint.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/cache_store.hpp"
#include "pipeline/workflow/workflow_source.hpp"
#include "record_fixtures.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using protocols::testing::same_bits;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The tiny workflow at 1e5 Pa with the servo gain the command sets on every stage.
nlohmann::json expected_workflow() {
  nlohmann::json doc = test::one_stress_workflow(3);
  for (const char* stage : {"compaction", "perturbation", "relaxation"})
    doc["preparation"][stage]["servo"]["gain_p"] = 0.5;
  doc["sweeps"][0]["amplitudes"] = {2e-6};
  return doc;
}

const NodeSpec& node_of(const Campaign& c, StageKind kind) {
  for (const NodeSpec& n : c.nodes)
    if (n.kind == kind) return n;
  throw std::runtime_error("no such node");
}

TEST(ProtocolCommand, PreparesTheWorkflowsSampleAndSweepsItAsTheWorkflowDoes) {
  const std::string dir = test::fresh_dir("protocol_command");
  const std::string cache = dir + "/cache", sample = dir + "/sample.h5", log = dir + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"protocol",
                                  "prepare",
                                  "--beads",
                                  "100",
                                  "--box",
                                  "2.5e-3",
                                  "--height",
                                  "8e-3",
                                  "--seed",
                                  "3",
                                  "--stress",
                                  "1e5",
                                  "--compaction-time",
                                  "3e-3",
                                  "--perturbation-time",
                                  "1e-3",
                                  "--relaxation-time",
                                  "2e-3",
                                  "--servo-gain",
                                  "0.5",
                                  "--cache",
                                  cache,
                                  "-j",
                                  "1",
                                  "-o",
                                  sample},
                                 log),
            0)
      << text_of(log);
  const nlohmann::json doc = expected_workflow();
  const Campaign expected = expand(parse_workflow(doc));
  const NodeSpec& prep = node_of(expected, StageKind::preparation);
  nlohmann::json record;
  const dem::DemState from_file = io::read_checkpoint(sample, &record);
  EXPECT_EQ(record.at("cache_key"), prep.key) << "not the workflow's preparation node";
  const CacheStore store(cache);
  const dem::DemState in_cache = load_entry_state(store, prep.key);
  ASSERT_EQ(from_file.particles.size(), in_cache.particles.size());
  for (std::size_t k = 0; k < in_cache.particles.size(); ++k)
    for (int d = 0; d < 3; ++d)
      EXPECT_TRUE(same_bits(from_file.particles.position[k][d], in_cache.particles.position[k][d]));

  ASSERT_EQ(test::run_grainsweep(
                {"protocol", "sweep",       sample,  "--amplitude", "2e-6", "--from",
                 "1.2e5",    "--to",        "4.2e5", "--count",     "3",    "--periods",
                 "10",       "--averaging", "6",     "--samples",   "20",   "--section-thickness",
                 "8e-4",     "--cache",     cache,   "-j",          "1"},
                log),
            0)
      << text_of(log);
  EXPECT_NE(text_of(log).find("omega_rad_s"), std::string::npos) << text_of(log);

  test::Recorder recorder;
  const RunReport report = test::run_in_process(doc, cache, recorder, 1);
  ASSERT_TRUE(report.complete());
  EXPECT_EQ(recorder.ran.count(prep.label), 0u) << "the workflow prepared its sample again";
  const LoadedWorkflow ran = load_campaign(dir + "/sample.sweep.json");
  const ColumnTable ours =
      load_entry_artifact(store, node_of(ran.campaign, StageKind::spectrum).key).table("spectrum");
  const ColumnTable theirs =
      load_entry_artifact(store, node_of(expected, StageKind::spectrum).key).table("spectrum");
  ASSERT_EQ(ours.names, theirs.names);
  for (std::size_t c = 0; c < ours.columns.size(); ++c)
    EXPECT_TRUE(same_bits(ours.columns[c], theirs.columns[c])) << ours.names[c];

  ASSERT_EQ(test::run_grainsweep({"protocol", "cycles", sample, "--transit-times", "10", "--cache",
                                  cache, "-j", "2"},
                                 log),
            0)
      << text_of(log);
  EXPECT_NE(text_of(log).find("K = "), std::string::npos) << text_of(log);
}

TEST(ProtocolCommand, ASampleFileWithoutItsStressNeedsOne) {
  const std::string dir = test::fresh_dir("protocol_command_stress");
  dem::DemState s;
  s.box = dem::PeriodicBox(2e-3, 2e-3);
  s.walls[1].y = 2e-3;
  s.particles.add(0, 3e-4, s.material.density, Vec3(1e-3, 1e-3, 1e-3));
  io::write_checkpoint(dir + "/bare.h5", s, nlohmann::json::object());
  const std::string log = dir + "/log.txt";
  EXPECT_EQ(test::run_grainsweep(
                {"protocol", "cycles", dir + "/bare.h5", "--cache", dir + "/cache"}, log),
            2);
  EXPECT_NE(text_of(log).find("--stress"), std::string::npos) << text_of(log);
}

}  // namespace
}  // namespace gs::pipeline
