#pragma once
// Progress on a terminal: a line when a node starts, finishes or is taken from the cache, and
// for running nodes at most one line every `interval` seconds with the node, its fraction,
// simulated time, steps/s and ETA; then the summary table.

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>

#include "pipeline/exec/executor.hpp"

namespace gs::pipeline {

class ConsoleObserver : public RunObserver {
 public:
  explicit ConsoleObserver(std::FILE* out = stdout, double interval_seconds = 5.0,
                           bool quiet = false);
  void started(const NodeSpec& node, bool dem) override;
  void progress(const NodeSpec& node, const NodeProgress& p) override;
  void finished(const NodeSpec& node, const NodeReport& r) override;
  void warning(const std::string& text) override;
  void event(const NodeSpec& node, const std::string& tag, const std::string& text) override;

 private:
  struct Running {
    std::chrono::steady_clock::time_point start, last_print;
  };
  std::FILE* out_;
  double interval_;
  bool quiet_;
  std::mutex mutex_;
  std::map<std::string, Running> running_;
};

/// The table printed after a run; its last line reads
/// "nodes run: R, reused from cache: C, total: T".
void print_run_summary(std::FILE* out, const Campaign& campaign, const RunReport& report);

/// "1h02m03s", "4m05s", "12.3s".
std::string format_duration(double seconds);
/// 12345678 -> "12,345,678".
std::string format_count(std::int64_t n);

}  // namespace gs::pipeline
