// Resumability of the grainsweep binary: a run killed (SIGKILL) or interrupted (SIGINT) in the
// middle of a sweep, then restarted with the same command, exports exactly the same bytes as an
// uninterrupted run in another cache.

#include <gtest/gtest.h>

#include <filesystem>

#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    nlohmann::json doc = test::tiny_workflow();
    doc["cycles"]["enabled"] = false;  // not what is tested here
    doc["sweeps"][0]["frequencies"]["count"] = 8;
    workflow_ = test::write_json(dir_ + "/tiny.json", doc);
    log_ = dir_ + "/log.txt";
  }
  /// Runs uninterrupted into cache "reference" and exports it.
  std::string reference_export() {
    const std::string cache = dir_ + "/reference", out = dir_ + "/reference-export";
    EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", cache, "-q"}, log_), 0);
    EXPECT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", out}, log_), 0);
    return out;
  }
  std::string dir_, workflow_, log_;
};

TEST_F(Resume, KilledMidSweepResumesBitwise) {
  const std::string reference = reference_export();
  const std::string cache = dir_ + "/killed";
  const pid_t pid = test::spawn_grainsweep({"run", workflow_, "--cache", cache, "-q"}, log_);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(test::wait_until(pid, [&] { return test::sweep_checkpoint_exists(cache); }))
      << "the run ended before its first sweep checkpoint; see " << log_;
  ::kill(pid, SIGKILL);
  EXPECT_EQ(test::wait_child(pid), 128 + SIGKILL);
  // status sees the interrupted sweep as partial, with its checkpoint.
  const std::string status_log = dir_ + "/status.txt";
  EXPECT_EQ(test::run_grainsweep({"status", workflow_, "--cache", cache}, status_log), 0);
  const std::string status = test::read_file(status_log);
  EXPECT_NE(status.find("partial"), std::string::npos) << status;
  EXPECT_NE(status.find("checkpoint after"), std::string::npos) << status;
  EXPECT_NE(status.find("total: "), std::string::npos) << status;
  // The restart must resume at least one sweep from its checkpoint.
  const std::string resumed_log = dir_ + "/resumed.txt";
  EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", cache}, resumed_log), 0);
  EXPECT_NE(test::read_file(resumed_log).find("(resumed)"), std::string::npos)
      << test::read_file(resumed_log);
  const std::string out = dir_ + "/killed-export";
  EXPECT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", out}, log_), 0);
  test::expect_same_exports(reference, out);
}

TEST_F(Resume, InterruptStopsCleanlyAndResumesBitwise) {
  const std::string reference = reference_export();
  const std::string cache = dir_ + "/interrupted";
  const std::string first_log = dir_ + "/first.txt";
  const pid_t pid = test::spawn_grainsweep({"run", workflow_, "--cache", cache}, first_log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(test::wait_until(pid, [&] { return test::sweep_checkpoint_exists(cache); }));
  ::kill(pid, SIGINT);
  EXPECT_EQ(test::wait_child(pid), 130) << test::read_file(first_log);
  EXPECT_NE(test::read_file(first_log).find("checkpoint kept"), std::string::npos)
      << test::read_file(first_log);
  EXPECT_TRUE(fs::is_empty(cache + "/tmp"));
  EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", cache, "-q"}, log_), 0);
  const std::string out = dir_ + "/interrupted-export";
  EXPECT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", out}, log_), 0);
  test::expect_same_exports(reference, out);
}

TEST_F(Resume, InvalidWorkflowWritesNothing) {
  const std::string bad = test::write_json(
      dir_ + "/bad.json", nlohmann::json::parse(R"({"samples": {"stresses": [1e5, -1]}})"));
  const std::string cache = dir_ + "/never-created";
  EXPECT_EQ(test::run_grainsweep({"run", bad, "--cache", cache}, log_), 2);
  EXPECT_FALSE(fs::exists(cache));
  EXPECT_EQ(test::run_grainsweep({"validate", bad}, log_), 2);
  const std::string log = test::read_file(log_);
  EXPECT_NE(log.find("samples.stresses[1]"), std::string::npos) << log;
}

TEST_F(Resume, TwoRunsShareACacheAndComputeEachNodeOnce) {
  const std::string reference = reference_export();
  const std::string cache = dir_ + "/shared", first = dir_ + "/first.txt",
                    second = dir_ + "/second.txt";
  const pid_t a = test::spawn_grainsweep({"run", workflow_, "--cache", cache, "-j", "1"}, first);
  ASSERT_GT(a, 0);
  ASSERT_TRUE(test::wait_until(a, [&] { return fs::exists(cache + "/locks"); }));
  const pid_t b = test::spawn_grainsweep({"run", workflow_, "--cache", cache, "-j", "1"}, second);
  ASSERT_GT(b, 0);
  // gc needs the cache to itself: it refuses while the runs share it.
  const std::string gc_log = dir_ + "/gc.txt";
  EXPECT_EQ(test::run_grainsweep({"gc", workflow_, "--cache", cache}, gc_log), 2);
  EXPECT_NE(test::read_file(gc_log).find("is in use by"), std::string::npos)
      << test::read_file(gc_log);
  EXPECT_EQ(test::wait_child(a), 0) << test::read_file(first);
  EXPECT_EQ(test::wait_child(b), 0) << test::read_file(second);
  // Every node was computed by exactly one of the two runs.
  const std::string logs = test::read_file(first) + test::read_file(second);
  const Campaign c = expand(load_workflow(workflow_));
  for (const NodeSpec& n : c.nodes) {
    int done = 0;
    for (std::size_t at = logs.find("[done  ] " + n.label + " "); at != std::string::npos;
         at = logs.find("[done  ] " + n.label + " ", at + 1))
      ++done;
    EXPECT_EQ(done, 1) << n.label << "\n" << logs;
  }
  const std::string out = dir_ + "/shared-export";
  EXPECT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", out}, log_), 0);
  test::expect_same_exports(reference, out);
}

}  // namespace
}  // namespace gs::pipeline
