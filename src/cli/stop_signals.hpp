#pragma once
// SIGINT and SIGTERM as a request to stop: while a StopOnSignals is alive, either signal sets a
// flag that the stages check at step boundaries (they checkpoint and return), and a second
// signal has its default action (the process dies at once). The exit status says which signal
// stopped the command: 130 for SIGINT, 143 for SIGTERM (128 + the signal's number, as a shell
// reports a process killed by it).

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace gs::cli {

class StopOnSignals {
 public:
  /// `why()` says what the command is still doing; after a signal it is printed to stderr every
  /// `grace_seconds` while the command has not stopped, so a slow stop is never silent.
  explicit StopOnSignals(std::function<std::string()> why, double grace_seconds = 5.0);
  ~StopOnSignals();  ///< restores the default actions
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  const std::atomic<bool>* flag() const;
  bool stop_requested() const;
  /// 128 + the first signal received (130, 143); 0 when none was.
  int exit_code() const;

 private:
  void watch();
  std::function<std::string()> why_;
  double grace_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread watchdog_;
};

}  // namespace gs::cli
