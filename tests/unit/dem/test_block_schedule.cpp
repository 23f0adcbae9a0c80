// BlockSchedule: every block runs exactly once whatever the split, and the split follows the
// measured time of the runs.

#include "dem/block_schedule.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace gs::dem {
namespace {

TEST(BlockSchedule, RunsEveryBlockOnceForAnyThreadAndBlockCount) {
  for (int threads = 1; threads <= 4; ++threads) {
    RunTeam team(threads);
    BlockSchedule schedule;
    for (std::size_t blocks : {0u, 1u, 2u, 3u, 7u, 33u}) {
      std::vector<std::atomic<int>> runs(blocks);
      // Past several rebalances, so that moved boundaries are covered too.
      const int calls = 3 * BlockSchedule::kRebalanceCalls + 5;
      for (int c = 0; c < calls; ++c) schedule.run(team, blocks, [&](std::size_t b) { ++runs[b]; });
      for (std::size_t b = 0; b < blocks; ++b)
        EXPECT_EQ(runs[b].load(), calls) << "threads " << threads << ", blocks " << blocks;
    }
  }
}

// The rebalance rule on given run times (the timed runs themselves are at the mercy of the
// machine's load, so the rule is tested on its own): blocks 0-3 cost 40 us each and 4-7 nothing.
TEST(BlockSchedule, BoundaryMovesTowardsTheSlowerRunUntilEven) {
  const auto busy_of = [](const std::vector<std::size_t>& split) {
    std::vector<double> busy(split.size() - 1, 0.0);
    for (std::size_t t = 0; t + 1 < split.size(); ++t)
      for (std::size_t b = split[t]; b < split[t + 1]; ++b) busy[t] += b < 4 ? 40e-6 : 0.0;
    return busy;
  };
  std::vector<std::size_t> split = {0, 4, 8};
  const std::size_t expected[] = {3, 2, 2, 2, 2};  // one block a rebalance, then the even split
  for (std::size_t boundary : expected) {
    BlockSchedule::rebalance_split(split, busy_of(split));
    EXPECT_EQ(split[1], boundary);
    EXPECT_EQ(split[0], 0u);
    EXPECT_EQ(split[2], 8u);
  }
  // The other way round, and a run is never emptied.
  split = {0, 4, 8};
  std::vector<double> busy = {0.0, 1.0};
  for (int k = 0; k < 6; ++k) BlockSchedule::rebalance_split(split, busy);
  EXPECT_EQ(split[1], 7u);
  // Equal times: nothing moves; three runs move independently.
  split = {0, 3, 6, 9};
  BlockSchedule::rebalance_split(split, {1.0, 1.0, 1.0});
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 3, 6, 9}));
  BlockSchedule::rebalance_split(split, {3.0, 1.0, 1.0});
  EXPECT_EQ(split, (std::vector<std::size_t>{0, 2, 6, 9}));
}

}  // namespace
}  // namespace gs::dem
