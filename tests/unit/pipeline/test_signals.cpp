// Signals to `grainsweep run`: SIGTERM (what `timeout`, systemd and batch schedulers send) stops
// the run like SIGINT, at the next step boundary after a checkpoint, with exit status 143
// (130 for SIGINT, tested in test_resume.cpp); a stop that takes longer than a few seconds says
// what it is waiting for.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

#include "pipeline/store/cache_lock.hpp"
#include "pipeline/store/cache_store.hpp"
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
  // A run waits (--wait) while the cache is held exclusively (as gc holds it); SIGTERM cannot
  // stop it until the lock is free, and it says so. Once the lock is free it stops without
  // running anything.
  const std::string dir = test::fresh_dir("SlowStopSaysWhy");
  nlohmann::json doc = test::tiny_workflow();
  doc["cycles"]["enabled"] = false;
  const std::string workflow = test::write_json(dir + "/tiny.json", doc);
  const std::string cache = dir + "/cache", log = dir + "/second.txt";
  CacheStore(cache).open(CacheAccess::write);  // a new cache, marker and all
  std::optional<CacheLock> gc_lock;
  gc_lock.emplace(cache, CacheLock::Mode::exclusive, false, "gc (this test)");
  const pid_t run = test::spawn_grainsweep({"run", workflow, "--cache", cache, "--wait"}, log);
  ASSERT_GT(run, 0);
  ASSERT_TRUE(test::wait_until(run, [&] {
    return test::read_file(log).find("waiting for it") != std::string::npos;
  })) << test::read_file(log);
  ::kill(run, SIGTERM);
  const bool explained = test::wait_until(
      run, [&] { return test::read_file(log).find("still stopping") != std::string::npos; }, 20);
  gc_lock.reset();
  EXPECT_TRUE(explained) << test::read_file(log);
  EXPECT_NE(test::read_file(log).find("no node has started yet"), std::string::npos)
      << test::read_file(log);
  EXPECT_EQ(test::wait_child(run), 143) << test::read_file(log);
  EXPECT_EQ(test::read_file(log).find("[start ]"), std::string::npos) << test::read_file(log);
}

}  // namespace
}  // namespace gs::pipeline
