// Signals to `grainsweep run`: SIGTERM (what `timeout`, systemd and batch schedulers send) stops
// the run like SIGINT, at the next step boundary after a checkpoint, with exit status 143
// (130 for SIGINT, tested in test_resume.cpp); a stop that takes longer than a few seconds says
// what it is waiting for.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

TEST(Signals, SigtermStopsAtACheckpointWithStatus143AndResumes) {
  const std::string dir = test::fresh_dir("SigtermStops");
  nlohmann::json doc = test::tiny_workflow();
  doc["cycles"]["enabled"] = false;
  doc["sweeps"][0]["frequencies"]["count"] = 8;
  const std::string workflow = test::write_json(dir + "/tiny.json", doc);
  const std::string cache = dir + "/cache", log = dir + "/first.txt";
  const pid_t pid = test::spawn_grainsweep({"run", workflow, "--cache", cache}, log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(test::wait_until(pid, [&] { return test::sweep_checkpoint_exists(cache); }))
      << test::read_file(log);
  ::kill(pid, SIGTERM);
  EXPECT_EQ(test::wait_child(pid), 143) << test::read_file(log);
  EXPECT_NE(test::read_file(log).find("checkpoint kept"), std::string::npos)
      << test::read_file(log);
  const std::string resumed = dir + "/resumed.txt";
  EXPECT_EQ(test::run_grainsweep({"run", workflow, "--cache", cache}, resumed), 0);
  EXPECT_NE(test::read_file(resumed).find("(resumed)"), std::string::npos)
      << test::read_file(resumed);
}

TEST(Signals, AStopThatCannotHappenSoonSaysWhy) {
  // A second run waits (--wait) for the lock of a first, long run; SIGTERM cannot stop it until
  // the lock is free, and it says so. Once the first run is gone it stops without running.
  const std::string dir = test::fresh_dir("SlowStopSaysWhy");
  const std::string workflow = test::write_json(dir + "/paper.json", nlohmann::json::object());
  const std::string cache = dir + "/cache", first_log = dir + "/first.txt",
                    second_log = dir + "/second.txt";
  const pid_t first = test::spawn_grainsweep({"run", workflow, "--cache", cache, "-q"}, first_log);
  ASSERT_GT(first, 0);
  ASSERT_TRUE(test::wait_until(first, [&] {
    return fs::exists(cache + "/lock") && !test::read_file(cache + "/lock").empty();
  })) << test::read_file(first_log);
  const pid_t second =
      test::spawn_grainsweep({"run", workflow, "--cache", cache, "--wait"}, second_log);
  ASSERT_GT(second, 0);
  ASSERT_TRUE(test::wait_until(second, [&] {
    return test::read_file(second_log).find("waiting for it") != std::string::npos;
  })) << test::read_file(second_log);
  ::kill(second, SIGTERM);
  const bool explained = test::wait_until(
      second,
      [&] { return test::read_file(second_log).find("still stopping") != std::string::npos; }, 20);
  ::kill(first, SIGKILL);
  test::wait_child(first);
  EXPECT_TRUE(explained) << test::read_file(second_log);
  EXPECT_NE(test::read_file(second_log).find("no node has started yet"), std::string::npos)
      << test::read_file(second_log);
  EXPECT_EQ(test::wait_child(second), 143) << test::read_file(second_log);
}

}  // namespace
}  // namespace gs::pipeline
