#pragma once
// Running campaigns from tests: in-process (recording which nodes ran) and as a child process
// of the grainsweep binary (for kill and signal tests).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/campaign_run.hpp"
#include "pipeline/workflow/parse_workflow.hpp"

extern char** environ;

namespace gs::pipeline::test {

/// Records the labels of the nodes that ran (not those taken from the cache).
class Recorder : public RunObserver {
 public:
  void started(const NodeSpec& node, bool dem) override {
    std::lock_guard<std::mutex> guard(mutex_);
    if (dem) dem_start_order.push_back(node.label);
  }
  void finished(const NodeSpec& node, const NodeReport& r) override {
    std::lock_guard<std::mutex> guard(mutex_);
    if (r.outcome == NodeOutcome::ran) ran.insert(node.label);
    if (r.outcome == NodeOutcome::failed) failed.push_back(node.label + ": " + r.error);
  }
  void warning(const std::string& text) override {
    std::lock_guard<std::mutex> guard(mutex_);
    warnings.push_back(text);
  }
  std::set<std::string> ran;
  std::vector<std::string> failed, warnings;
  std::vector<std::string> dem_start_order;  ///< DEM nodes, as they started

 private:
  std::mutex mutex_;
};

inline RunReport run_in_process(const nlohmann::json& doc, const std::string& cache,
                                Recorder& recorder, int threads = 2, int max_dem_states = 0) {
  LoadedWorkflow w;
  w.source = "test";
  w.workflow = parse_workflow(doc);
  w.campaign = expand(w.workflow);
  RunOptions options;
  options.threads = threads;
  options.max_dem_states = max_dem_states;
  return run_campaign(w, {cache, false}, options, recorder);
}

/// Starts `program` with `args`; stdout and stderr go to `log`.
inline pid_t spawn_program(const std::string& program, const std::vector<std::string>& args,
                           const std::string& log) {
  std::vector<std::string> all = {program};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// Exit status of a child (128 + signal when killed by one).
inline int wait_child(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

/// Starts the grainsweep binary with `args`; stdout and stderr go to `log`.
inline pid_t spawn_grainsweep(const std::vector<std::string>& args, const std::string& log) {
  return spawn_program(GS_GRAINSWEEP_BIN, args, log);
}

inline int run_grainsweep(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = spawn_grainsweep(args, log);
  return pid > 0 ? wait_child(pid) : -1;
}

inline int run_program(const std::string& program, const std::vector<std::string>& args,
                       const std::string& log) {
  const pid_t pid = spawn_program(program, args, log);
  return pid > 0 ? wait_child(pid) : -1;
}

/// Polls `ready` every 2 ms until it holds or the child exits; true if it held first.
inline bool wait_until(pid_t pid, const std::function<bool()>& ready, double timeout_s = 60) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
         timeout_s) {
    if (ready()) return true;
    int status;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

/// Polls `ready` every 2 ms for up to `timeout_s`; true if it held.
inline bool wait_for(const std::function<bool()>& ready, double timeout_s = 30) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() <
         timeout_s) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A sweep checkpoint exists under cache/partial (progress.json of stage "sweep").
inline bool sweep_checkpoint_exists(const std::string& cache) {
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(cache + "/partial", ec);
       !ec && it != std::filesystem::end(it); it.increment(ec)) {
    const std::string progress = read_file(it->path().string() + "/progress.json");
    if (progress.find("\"sweep\"") != std::string::npos &&
        std::filesystem::exists(it->path().string() + "/checkpoint.h5"))
      return true;
  }
  return false;
}

/// Every regular file under `dir`, as relative paths.
inline std::set<std::string> files_under(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(std::filesystem::relative(e.path(), dir).string());
  return out;
}

/// Two export folders hold the same files with the same bytes (HDF5 snapshots aside: they carry
/// creation times).
inline void expect_same_exports(const std::string& a, const std::string& b) {
  const auto files = files_under(a);
  EXPECT_EQ(files, files_under(b));
  EXPECT_GT(files.size(), 10u);
  for (const std::string& f : files) {
    if (f.find("snapshot") != std::string::npos) continue;
    EXPECT_EQ(read_file(a + "/" + f), read_file(b + "/" + f)) << f;
  }
}

}  // namespace gs::pipeline::test
