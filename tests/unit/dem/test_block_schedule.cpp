// BlockSchedule: every block runs exactly once whatever the split, and the split follows the
// measured time of the runs.

#include "dem/block_schedule.hpp"

#include <gtest/gtest.h>
#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <vector>

namespace gs::dem {
namespace {

TEST(BlockSchedule, RunsEveryBlockOnceForAnyThreadAndBlockCount) {
  for (int threads = 1; threads <= 4; ++threads) {
    tbb::task_arena arena(threads);
    BlockSchedule schedule;
    for (std::size_t blocks : {0u, 1u, 2u, 3u, 7u, 33u}) {
      std::vector<std::atomic<int>> runs(blocks);
      // Past several rebalances, so that moved boundaries are covered too.
      const int calls = 3 * BlockSchedule::kRebalanceCalls + 5;
      arena.execute([&] {
        for (int c = 0; c < calls; ++c)
          schedule.run(blocks, threads, [&](std::size_t b) { ++runs[b]; });
      });
      for (std::size_t b = 0; b < blocks; ++b)
        EXPECT_EQ(runs[b].load(), calls) << "threads " << threads << ", blocks " << blocks;
    }
  }
}

TEST(BlockSchedule, BoundaryMovesTowardsTheSlowerRun) {
  constexpr int kThreads = 2;
  constexpr std::size_t kBlocks = 8;
  tbb::task_arena arena(kThreads);
  BlockSchedule schedule;
  // Blocks 0-3 (the first run's) take 40 us each, the others nothing: rebalances move the
  // boundary left one block at a time to the even split at block 2, and no further (from
  // there, moving a block either way would lengthen the slower run).
  const auto body = [](std::size_t b) {
    if (b >= 4) return;
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(40);
    while (std::chrono::steady_clock::now() < until) {
    }
  };
  arena.execute([&] {
    schedule.run(kBlocks, kThreads, body);
    EXPECT_EQ(schedule.first_block(1), 4u) << "equal runs to begin with";
    for (int c = 1; c < 5 * BlockSchedule::kRebalanceCalls; ++c)
      schedule.run(kBlocks, kThreads, body);
  });
  EXPECT_EQ(schedule.first_block(0), 0u);
  EXPECT_EQ(schedule.first_block(1), 2u);
  EXPECT_EQ(schedule.first_block(2), kBlocks);
}

}  // namespace
}  // namespace gs::dem
