#include "cli/stop_signals.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>

namespace gs::cli {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void on_stop_signal(int number) {
  // Only async-signal-safe work here: two atomic stores and signal().
  int none = 0;
  g_signal.compare_exchange_strong(none, number);
  g_stop.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

StopOnSignals::StopOnSignals(std::function<std::string()> why, double grace_seconds)
    : why_(std::move(why)), grace_(grace_seconds) {
  g_stop.store(false);
  g_signal.store(0);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  watchdog_ = std::thread([this] { watch(); });
}

StopOnSignals::~StopOnSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  {
    std::lock_guard<std::mutex> guard(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  watchdog_.join();
}

const std::atomic<bool>* StopOnSignals::flag() const {
  return &g_stop;
}

bool StopOnSignals::stop_requested() const {
  return g_stop.load();
}

int StopOnSignals::exit_code() const {
  const int number = g_signal.load();
  return number == 0 ? 0 : 128 + number;
}

void StopOnSignals::watch() {
  using Clock = std::chrono::steady_clock;
  std::unique_lock<std::mutex> lock(mutex_);
  // A signal handler cannot notify a condition variable: poll the flag (10 times a second).
  while (!done_ && !g_stop.load()) wake_.wait_for(lock, std::chrono::milliseconds(100));
  const auto signalled = Clock::now();
  auto next = signalled +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace_));
  while (!done_) {
    if (wake_.wait_until(lock, next, [this] { return done_; })) break;
    const double waited = std::chrono::duration<double>(Clock::now() - signalled).count();
    std::fprintf(stderr,
                 "grainsweep: still stopping %.0f s after the signal: %s; a second signal "
                 "stops at once (the checkpoints written so far are kept)\n",
                 waited, why_().c_str());
    std::fflush(stderr);
    next += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(grace_));
  }
}

}  // namespace gs::cli
