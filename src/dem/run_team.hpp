#pragma once
// The threads of one stepper's parallel passes: the calling thread and threads - 1 workers of
// its own, which wait between passes spinning for a short while, then asleep.
//
// A pass of the stepper takes 50-100 us at 2 threads (4100 beads), one pass per step. Through
// TBB's parallel_for the second run begins a median 1.1 us after the first, and the caller sees
// the last one end 1.0 us after it does: 2-4 % of a pass. Here a pass starts with one store that
// the spinning workers see (a cache-line transfer between the cores), and ends when the caller
// sees the count of runs left reach zero: 0.1 us and 0.3 us.
//
// Run r is taken by worker r when it comes in time, so that each core reads back the data it
// wrote in the last pass. Every run is claimed once, though, by whichever thread claims it
// first: the caller, done with run 0, takes any run still unclaimed (a worker descheduled, or
// asleep and not yet woken), so that a pass never waits for a thread that is not running. The
// bodies must therefore give the same results whichever thread runs them, and may wait only for
// work that a running thread has taken on, never for another run to begin: one thread may take
// several runs, one after the other, in any order.

#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace gs::dem {

class RunTeam {
 public:
  /// threads >= 1: the caller and threads - 1 workers started here.
  explicit RunTeam(int threads);
  ~RunTeam();
  RunTeam(const RunTeam&) = delete;
  RunTeam& operator=(const RunTeam&) = delete;

  int threads() const { return threads_; }
  /// Runs dispatched to the team so far (threads() a pass), and those of them that a thread
  /// other than their own took (its worker late or asleep).
  std::uint64_t runs() const { return passes_ * std::uint64_t(threads_); }
  std::uint64_t runs_taken_over() const { return taken_over_.load(std::memory_order_relaxed); }

  /// Calls body(run) once for every run in [0, threads()) and returns when all are done (their
  /// writes then visible to the caller). An exception thrown by a run is rethrown here, after
  /// the other runs end. Not reentrant: one pass at a time, from one calling thread.
  template <class F>
  void run(F&& body) {
    if (threads_ == 1) {
      body(0);
      return;
    }
    using Body = std::remove_reference_t<F>;
    dispatch([](void* f, int r) { (*static_cast<Body*>(f))(r); },
             const_cast<void*>(static_cast<const void*>(&body)));
  }

  /// How long a worker spins for the next pass before it sleeps [s]: longer than the gap
  /// between two steps' passes, far shorter than the work between two runs of the stepper.
  static constexpr double kSpinSeconds = 50e-6;

 private:
  using Call = void (*)(void*, int);
  void dispatch(Call call, void* body);
  void work(int self);
  /// Claims run r for pass `pass`; false if some thread already has.
  bool claim(int r, std::uint64_t pass);
  void execute(int r, int by);

  int threads_;
  // Written by the caller once per pass, read by every spinning worker: on one line.
  struct alignas(128) Pass {
    std::atomic<std::uint64_t> number{0};
    Call call = nullptr;
    void* body = nullptr;
    bool stop = false;
  } pass_;
  struct alignas(128) Counter {
    std::atomic<int> value{0};
  };
  Counter remaining_;  // runs of this pass not yet done
  Counter sleepers_;   // workers asleep, or about to sleep, on pass_.number
  // Per run: the last pass it was claimed in, each on its own line.
  struct alignas(128) Claim {
    std::atomic<std::uint64_t> pass{0};
  };
  std::unique_ptr<Claim[]> claimed_;
  std::uint64_t passes_ = 0;
  std::atomic<std::uint64_t> taken_over_{0};
  std::mutex error_mutex_;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace gs::dem
