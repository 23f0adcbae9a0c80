// RunTeam: every run of every pass runs exactly once and its writes are seen by the caller, with
// threads asleep, spinning or outnumbering the cores; a run's exception reaches the caller.

#include "dem/run_team.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace gs::dem {
namespace {

// Plain (non-atomic) counters: a run's write must be visible to the caller once run() returns.
void expect_every_run_once(RunTeam& team, int passes) {
  const int threads = team.threads();
  std::vector<long> done(std::size_t(threads) * 16, 0);  // 16 apart: a line each
  for (int p = 0; p < passes; ++p) {
    team.run([&](int r) { done[std::size_t(r) * 16] += p + 1; });
    for (int r = 0; r < threads; ++r)
      ASSERT_EQ(done[std::size_t(r) * 16], long(p + 1) * (p + 2) / 2)
          << "run " << r << " of pass " << p << ", " << threads << " threads";
  }
}

TEST(RunTeam, RunsEveryRunOnceInEveryPass) {
  // Up to 4 x a 2-core machine's cores: the caller then takes the runs of descheduled workers.
  for (int threads : {1, 2, 3, 4, 8}) {
    RunTeam team(threads);
    expect_every_run_once(team, 20000);
  }
}

TEST(RunTeam, WakesWorkersThatFellAsleep) {
  RunTeam team(3);
  for (int round = 0; round < 5; ++round) {
    // Far past the spin window: the workers sleep, and the next pass must wake or outrun them.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    expect_every_run_once(team, 50);
  }
}

TEST(RunTeam, AWorkerTakesRunsNotOnlyTheCaller) {
  // Which thread takes a run is not a rule (a descheduled worker's run is taken by the caller),
  // and a loaded machine may deschedule the worker often: only that it takes some is asserted.
  RunTeam team(2);
  int own = 0;
  const int passes = 2000;
  for (int p = 0; p < passes; ++p) {
    std::thread::id ids[2];
    team.run([&](int r) {
      ids[r] = std::this_thread::get_id();
      // Long enough for the worker to claim run 1 before the caller is done with run 0.
      const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
      while (std::chrono::steady_clock::now() < until) {
      }
    });
    own += ids[0] != ids[1];
  }
  EXPECT_GT(own, 0);
  // Every pass with one thread for both runs counts one run taken over.
  EXPECT_EQ(team.runs(), std::uint64_t(2 * passes));
  EXPECT_EQ(team.runs_taken_over(), std::uint64_t(passes - own));
}

TEST(RunTeam, ARunsExceptionReachesTheCallerAfterTheOthersEnd) {
  RunTeam team(3);
  std::vector<int> done(3, 0);
  EXPECT_THROW(team.run([&](int r) {
    done[std::size_t(r)] = 1;
    if (r == 1) throw std::runtime_error("run 1 failed");
  }),
               std::runtime_error);
  EXPECT_EQ(done, (std::vector<int>{1, 1, 1}));
  // The team goes on after it.
  expect_every_run_once(team, 100);
}

}  // namespace
}  // namespace gs::dem
