#include "cli/bench_cores.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"

namespace gs::cli {
namespace {

struct CoresOptions {
  std::vector<int> cpus;  // empty: every CPU this process may run on
  int round_trips = 20'000;
  int repeats = 5;
};

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return {};
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

/// "0-3,8,10-11"
std::string cpu_list(const std::vector<int>& cpus) {
  std::string out;
  for (std::size_t i = 0; i < cpus.size();) {
    std::size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(cpus[i]);
    if (j > i) out += '-' + std::to_string(cpus[j]);
    i = j + 1;
  }
  return out;
}

bool pin_this_thread(int cpu) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
}

// The ball alone on its line (and the line's neighbour, which the adjacent-line prefetcher
// fetches with it), so that only the ball crosses between the two cores.
struct alignas(128) Ball {
  std::atomic<long> count{0};
};

/// Mean time of one round trip of a cache line between CPUs a and b [ns]: a thread on each
/// passes a counter back and forth, each waiting for the other's increment.
double round_trip_ns(int a, int b, int trips) {
  Ball ball;
  const long last = 2L * trips;
  bool pinned_b = true;
  std::thread partner([&] {
    pinned_b = pin_this_thread(b);
    for (long n = 1; n < last; n += 2) {
      while (ball.count.load(std::memory_order_acquire) != n) {
      }
      ball.count.store(n + 1, std::memory_order_release);
    }
  });
  cpu_set_t caller;
  const bool saved = pthread_getaffinity_np(pthread_self(), sizeof caller, &caller) == 0;
  const bool pinned_a = pin_this_thread(a);
  // The first trips are not timed: they wait for the partner to start.
  const long warm = std::min<long>(last, 200);
  std::chrono::steady_clock::time_point start;
  for (long n = 0; n < last; n += 2) {
    if (n == warm) start = std::chrono::steady_clock::now();
    while (ball.count.load(std::memory_order_acquire) != n) {
    }
    ball.count.store(n + 1, std::memory_order_release);
  }
  while (ball.count.load(std::memory_order_acquire) != last) {
  }
  const auto end = std::chrono::steady_clock::now();
  partner.join();
  if (saved) pthread_setaffinity_np(pthread_self(), sizeof caller, &caller);
  if (!pinned_a || !pinned_b)
    throw InputError(msg("--cpus: cannot run a thread on CPU ", pinned_a ? b : a));
  if (warm >= last) return 0;
  return std::chrono::duration<double, std::nano>(end - start).count() /
         (double(last - warm) / 2.0);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

void run_cores(const CoresOptions& o) {
  const std::vector<int> allowed = allowed_cpus();
  std::vector<int> cpus = o.cpus.empty() ? allowed : o.cpus;
  for (int c : cpus)
    if (std::find(allowed.begin(), allowed.end(), c) == allowed.end())
      throw InputError(msg("--cpus: CPU ", c,
                           " is not one this process may run on (expected one of ",
                           cpu_list(allowed), ")"));
  if (cpus.size() < 2)
    throw InputError(msg("--cpus: expected at least two CPUs, got ", cpus.size()));
  std::printf("cache-line round trip between CPUs (%d trips, median of %d) [ns]\n", o.round_trips,
              o.repeats);
  std::printf("%6s %6s %10s %10s %10s\n", "cpu", "cpu", "median", "min", "max");
  std::vector<double> medians;
  for (std::size_t i = 0; i < cpus.size(); ++i)
    for (std::size_t j = i + 1; j < cpus.size(); ++j) {
      std::vector<double> t;
      for (int r = 0; r < o.repeats; ++r)
        t.push_back(round_trip_ns(cpus[i], cpus[j], o.round_trips));
      const double m = median(t);
      medians.push_back(m);
      std::printf("%6d %6d %10.1f %10.1f %10.1f\n", cpus[i], cpus[j], m,
                  *std::min_element(t.begin(), t.end()), *std::max_element(t.begin(), t.end()));
    }
  // Machine-readable: the first pair (the two CPUs a 2-thread run gets first), then the range.
  std::printf("round_trip_ns=%.1f min_ns=%.1f max_ns=%.1f\n", medians.front(),
              *std::min_element(medians.begin(), medians.end()),
              *std::max_element(medians.begin(), medians.end()));
}

}  // namespace

void add_bench_cores_command(CLI::App& bench) {
  auto [c, o] = add_subcommand<CoresOptions>(
      bench, "cores",
      "Time a cache line's round trip between every pair of CPUs (what threads pay to share data)");
  c->add_option("--cpus", o->cpus, "CPUs to pair (default: every CPU this process may use)")
      ->delimiter(',')
      ->check(CLI::Range(0, CPU_SETSIZE - 1));
  c->add_option("--round-trips", o->round_trips, "Timed round trips per measurement")
      ->capture_default_str()
      ->check(integer_in(1, 100'000'000, "a round-trip count"));
  c->add_option("--repeats", o->repeats, "Measurements per pair (the median is reported)")
      ->capture_default_str()
      ->check(integer_in(1, 1000, "a repeat count"));
  c->callback([o] { run_cores(*o); });
}

}  // namespace gs::cli
