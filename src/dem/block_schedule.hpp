#pragma once
// Which thread runs which blocks of beads in one parallel pass of the stepper.
//
// Each thread takes one contiguous run of blocks, the same run from step to step, so that the
// data one pass writes is read back by the same core in the next (TBB's own partitioners, which
// hand blocks out anew each time, were measured 20-30 % slower on the 4100-bead bench). Equal
// runs are not equal work, though: measured at 2 threads, the thread next to the other one's
// beads spent up to 40 % longer in a pass, the pair pass and the bead pass being slow on
// opposite threads (the lines of the shared boundary move between the cores), and one core of a
// shared machine can be slower than the other for a while. So every run is timed, and every
// kRebalanceCalls calls a boundary moves by one block towards the run that took longer, where
// that shortens the slower of the two.
//
// The schedule decides only who computes a block, never what it computes or in which order
// results are summed: a pass gives the same bits for any schedule and thread count.

#include <chrono>
#include <cstddef>
#include <vector>

#include "dem/run_team.hpp"

namespace gs::dem {

class BlockSchedule {
 public:
  static constexpr int kRebalanceCalls = 64;

  /// Calls body(run, first, last) once for every run of `team`, whose blocks [first, last) cover
  /// [0, blocks) in order of run; body(0, 0, blocks) with one thread.
  template <class F>
  void run_ranges(RunTeam& team, std::size_t blocks, F&& body) {
    const int threads = team.threads();
    if (threads <= 1 || blocks <= 1) {
      body(0, std::size_t(0), blocks);
      return;
    }
    fit(blocks, threads);
    team.run([&](int t) {
      const auto start = std::chrono::steady_clock::now();
      body(t, split_[t], split_[t + 1]);
      busy_[t].seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    if (++calls_ == kRebalanceCalls) rebalance();
  }

  /// Calls body(b) once for every b in [0, blocks), each run's blocks in order.
  template <class F>
  void run(RunTeam& team, std::size_t blocks, F&& body) {
    run_ranges(team, blocks, [&](int, std::size_t first, std::size_t last) {
      for (std::size_t b = first; b < last; ++b) body(b);
    });
  }

  /// The runs' blocks of the next run_ranges call: run t has [split[t], split[t + 1]).
  const std::vector<std::size_t>& next_split(std::size_t blocks, int threads) {
    // One run: the next call with several blocks and threads sets the split up anew (fit).
    if (threads <= 1 || blocks <= 1)
      split_ = {0, blocks};
    else
      fit(blocks, threads);
    return split_;
  }

  /// The rule of a rebalance, on its own: run boundaries `split` (run t: [split[t], split[t+1]))
  /// after runs that took `busy` seconds. Each boundary moves by at most one block, towards the
  /// run that took longer, where the move is predicted to shorten the longer of the two.
  static void rebalance_split(std::vector<std::size_t>& split, const std::vector<double>& busy);

 private:
  void reset(std::size_t blocks, int threads);
  void fit(std::size_t blocks, int threads) {
    if (split_.size() != std::size_t(threads) + 1 || split_.back() != blocks)
      reset(blocks, threads);
  }
  void rebalance();

  std::vector<std::size_t> split_;  // run t: blocks [split_[t], split_[t + 1])
  // Wall time of each run since the last rebalance [s]. Each run adds its own at the end of
  // every call, when the others may do the same: a line of its own, so that no run waits for
  // the line to come back from another core.
  struct alignas(128) RunBusy {
    double seconds = 0;
  };
  std::vector<RunBusy> busy_;
  int calls_ = 0;
};

}  // namespace gs::dem
