#include "cli/bench_cores.hpp"

#include <pthread.h>
#include <sched.h>

#ifdef __AVX__
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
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
  std::size_t handover_bytes = 0;  // 0: no handover timing
  int handovers = 2000;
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

// The turn alone on its line (and the line's neighbour, which the adjacent-line prefetcher
// fetches with it), so that only the turn crosses between the two cores outside the work.
struct alignas(128) Turn {
  std::atomic<long> count{0};
};

/// Runs on_a(n) on a thread pinned to CPU a for n = 0, 2, 4, ... and on_b(n) on one pinned to
/// CPU b for n = 1, 3, 5, ..., below `turns`, each waiting for the other's turn to end.
template <class A, class B>
void take_turns(int a, int b, long turns, A&& on_a, B&& on_b) {
  Turn turn;
  bool pinned_b = true;
  std::thread partner([&] {
    pinned_b = pin_this_thread(b);
    for (long n = 1; n < turns; n += 2) {
      while (turn.count.load(std::memory_order_acquire) != n) {
      }
      on_b(n);
      turn.count.store(n + 1, std::memory_order_release);
    }
  });
  cpu_set_t caller;
  const bool saved = pthread_getaffinity_np(pthread_self(), sizeof caller, &caller) == 0;
  const bool pinned_a = pin_this_thread(a);
  for (long n = 0; n < turns; n += 2) {
    while (turn.count.load(std::memory_order_acquire) != n) {
    }
    on_a(n);
    turn.count.store(n + 1, std::memory_order_release);
  }
  partner.join();
  if (saved) pthread_setaffinity_np(pthread_self(), sizeof caller, &caller);
  if (!pinned_a || !pinned_b)
    throw InputError(msg("--cpus: cannot run a thread on CPU ", pinned_a ? b : a));
}

using Clock = std::chrono::steady_clock;

/// Mean time of one round trip of a cache line between CPUs a and b [ns]: the two threads pass
/// the turn back and forth and do nothing else.
double round_trip_ns(int a, int b, int trips) {
  // The first trips (up to half) are not timed: they wait for the partner to start.
  const long turns = 2L * trips, warm = 2 * std::min<long>(100, trips / 2);
  Clock::time_point start, end;
  take_turns(
      a, b, turns + 1,
      [&](long n) {
        if (n == warm) start = Clock::now();
        if (n == turns) end = Clock::now();
      },
      [](long) {});
  return std::chrono::duration<double, std::nano>(end - start).count() /
         (double(turns - warm) / 2.0);
}

/// What handing `bytes` over between two cores costs: CPU b writes a buffer, CPU a then reads it
/// all, and so on. Mean times per handover [us]: a's read of what b wrote, b's write of lines a
/// holds (normal stores, which must first take them from a's cache), and the same write with
/// non-temporal stores (which go past the caches).
struct Handover {
  double read_us = 0, write_us = 0, stream_write_us = 0;
};

Handover handover(int a, int b, std::size_t bytes, int times) {
  const std::size_t n = std::max<std::size_t>(4, bytes / sizeof(double) / 4 * 4);
  double* buffer =
      static_cast<double*>(std::aligned_alloc(64, (n * sizeof(double) + 63) / 64 * 64));
  if (buffer == nullptr) throw std::bad_alloc();
  std::fill(buffer, buffer + n, 1.0);
  Handover out;
  volatile double sink = 0;
  for (const bool stream : {false, true}) {
    double read = 0, write = 0;
    take_turns(
        a, b, 2L * times + 2,
        [&](long n_turn) {
          if (n_turn == 0) return;  // b has not written yet
          const auto start = Clock::now();
          double sum = 0;
          for (std::size_t k = 0; k < n; k += 8) sum += buffer[k];  // one load per line
          read += std::chrono::duration<double, std::micro>(Clock::now() - start).count();
          sink = sink + sum;
        },
        [&](long n_turn) {
          const auto start = Clock::now();
          const double v = double(n_turn);
#ifdef __AVX__
          if (stream) {
            for (std::size_t k = 0; k < n; k += 4) _mm256_stream_pd(buffer + k, _mm256_set1_pd(v));
            _mm_sfence();
          } else {
            for (std::size_t k = 0; k < n; k += 4) _mm256_store_pd(buffer + k, _mm256_set1_pd(v));
          }
#else
          std::fill(buffer, buffer + n, v);
#endif
          write += std::chrono::duration<double, std::micro>(Clock::now() - start).count();
        });
    (stream ? out.stream_write_us : out.write_us) = write / double(times + 1);
    if (!stream) out.read_us = read / double(times);
  }
  std::free(buffer);
  return out;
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
  if (o.handover_bytes > 0) {
    const Handover h = handover(cpus[0], cpus[1], o.handover_bytes, o.handovers);
    std::printf(
        "handing %zu bytes from CPU %d to CPU %d and back, mean of %d [us]: CPU %d reads them "
        "%.2f (%.1f GB/s), CPU %d writes them again %.2f, with non-temporal stores %.2f\n",
        o.handover_bytes, cpus[1], cpus[0], o.handovers, cpus[0], h.read_us,
        double(o.handover_bytes) / (h.read_us * 1e3), cpus[1], h.write_us, h.stream_write_us);
    std::printf("handover_read_us=%.3f handover_write_us=%.3f handover_stream_write_us=%.3f\n",
                h.read_us, h.write_us, h.stream_write_us);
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
  c->add_option("--handover", o->handover_bytes,
                "Also time handing this many bytes between the first two CPUs (a 2-thread step's "
                "boundary beads: about 64 KB at 4100 beads); 0: not")
      ->capture_default_str()
      ->check(integer_in(0, 1LL << 30, "a byte count"));
  c->add_option("--handovers", o->handovers, "Timed handovers per store kind")
      ->capture_default_str()
      ->check(integer_in(1, 1'000'000, "a handover count"));
  c->callback([o] { run_cores(*o); });
}

}  // namespace gs::cli
