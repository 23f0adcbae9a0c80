#include "dem/run_team.hpp"

#include <chrono>

#if defined(__x86_64__) || defined(_M_X64)
#include <immintrin.h>
#define GS_CPU_RELAX() _mm_pause()
#else
#define GS_CPU_RELAX() std::atomic_signal_fence(std::memory_order_seq_cst)
#endif

namespace gs::dem {
namespace {

using Clock = std::chrono::steady_clock;

bool spun_longer_than(Clock::time_point start, double seconds) {
  return std::chrono::duration<double>(Clock::now() - start).count() > seconds;
}

}  // namespace

RunTeam::RunTeam(int threads)
    : threads_(threads < 1 ? 1 : threads),
      claimed_(std::make_unique<Claim[]>(std::size_t(threads_))) {
  workers_.reserve(std::size_t(threads_ - 1));
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { work(w); });
}

RunTeam::~RunTeam() {
  pass_.stop = true;
  pass_.number.fetch_add(1, std::memory_order_seq_cst);
  pass_.number.notify_all();
  for (std::thread& t : workers_) t.join();
}

bool RunTeam::claim(int r, std::uint64_t pass) {
  // Claims only grow: a worker late for an earlier pass cannot take a run of a later one.
  std::atomic<std::uint64_t>& claimed = claimed_[std::size_t(r)].pass;
  std::uint64_t seen = claimed.load(std::memory_order_relaxed);
  while (seen < pass)
    if (claimed.compare_exchange_weak(seen, pass, std::memory_order_acq_rel)) return true;
  return false;
}

void RunTeam::execute(int r, int by) {
  if (r != by) taken_over_.fetch_add(1, std::memory_order_relaxed);
  try {
    pass_.call(pass_.body, r);
  } catch (...) {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    if (!error_) error_ = std::current_exception();
  }
  remaining_.value.fetch_sub(1, std::memory_order_release);
}

void RunTeam::dispatch(Call call, void* body) {
  ++passes_;
  pass_.call = call;
  pass_.body = body;
  remaining_.value.store(threads_, std::memory_order_relaxed);
  const std::uint64_t pass = pass_.number.load(std::memory_order_relaxed) + 1;
  // Sequentially consistent with the sleepers' count: either a worker about to sleep sees this
  // pass, or this sees it asleep and wakes it.
  pass_.number.store(pass, std::memory_order_seq_cst);
  if (sleepers_.value.load(std::memory_order_seq_cst) > 0) pass_.number.notify_all();
  for (int r = 0; r < threads_; ++r)
    if (claim(r, pass)) execute(r, 0);
  // The runs left are running on workers.
  const Clock::time_point start = Clock::now();
  for (unsigned spins = 0; remaining_.value.load(std::memory_order_acquire) != 0; ++spins) {
    GS_CPU_RELAX();
    // Past the spin window the worker may have been descheduled: give it the core.
    if ((spins & 63) == 0 && spun_longer_than(start, kSpinSeconds)) std::this_thread::yield();
  }
  if (error_) {
    std::exception_ptr error = std::move(error_);
    error_ = nullptr;
    std::rethrow_exception(error);
  }
}

void RunTeam::work(int self) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t pass = pass_.number.load(std::memory_order_acquire);
    Clock::time_point start = Clock::now();
    for (unsigned spins = 0; pass == seen; ++spins) {
      GS_CPU_RELAX();
      if ((spins & 63) == 0 && spun_longer_than(start, kSpinSeconds)) {
        sleepers_.value.fetch_add(1, std::memory_order_seq_cst);
        if (pass_.number.load(std::memory_order_seq_cst) == seen)
          pass_.number.wait(seen, std::memory_order_seq_cst);
        sleepers_.value.fetch_sub(1, std::memory_order_seq_cst);
        start = Clock::now();
      }
      pass = pass_.number.load(std::memory_order_acquire);
    }
    seen = pass;
    if (pass_.stop) return;
    // Its own run first, then any other still unclaimed (a late worker's).
    for (int k = 0; k < threads_; ++k) {
      const int r = (self + k) % threads_;
      if (claim(r, pass)) execute(r, self);
    }
  }
}

}  // namespace gs::dem
