#include "cli/bench_memory.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"

namespace gs::cli {
namespace {

struct MemoryOptions {
  std::vector<double> sizes_mb = {0.5, 1, 2, 4, 8, 12, 16, 20, 24, 32, 48, 96};
  int repeats = 5;
};

/// The best of `repeats` timings of sweeps over three arrays of `bytes` in all, a = b + s c (the
/// STREAM triad), each timing at least 20 ms of sweeps: bytes read and written per second,
/// counting 8 bytes for each of b, c and a per element (a store's line fill not counted).
double triad_bytes_per_second(std::size_t bytes, int repeats) {
  const std::size_t n = std::max<std::size_t>(1, bytes / (3 * sizeof(double)));
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 3.0);
  const double scale = 1.5;
  double best = 0, sink = 0;
  using clock = std::chrono::steady_clock;
  for (int r = 0; r < repeats; ++r) {
    std::size_t sweeps = 0;
    const auto start = clock::now();
    double seconds = 0;
    do {
      double* __restrict out = a.data();
      const double* __restrict x = b.data();
      const double* __restrict y = c.data();
      for (std::size_t k = 0; k < n; ++k) out[k] = x[k] + scale * y[k];
      // Reads a back so that no sweep's stores can be dropped as unused.
      sink += out[sweeps % n];
      ++sweeps;
      seconds = std::chrono::duration<double>(clock::now() - start).count();
    } while (seconds < 0.02);
    best = std::max(best, double(sweeps) * double(3 * n * sizeof(double)) / seconds);
  }
  if (sink == -1.0) std::printf("%g\n", sink);  // never true: keeps sink alive
  return best;
}

void run_memory(const MemoryOptions& o) {
  std::printf(
      "one core sweeping a = b + s c over three arrays, best of %d [GB/s, 24 bytes per "
      "element]\n",
      o.repeats);
  std::printf("%12s %10s %12s\n", "footprint MB", "GB/s", "of smallest");
  std::vector<double> speeds;
  for (double mb : o.sizes_mb) {
    speeds.push_back(triad_bytes_per_second(std::size_t(mb * 1e6), o.repeats));
    std::printf("%12.1f %10.1f %12.2f\n", mb, 1e-9 * speeds.back(), speeds.back() / speeds.front());
  }
  std::string sizes, rates;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    char size[32], rate[32];
    std::snprintf(size, sizeof size, "%s%g", k ? "," : "", o.sizes_mb[k]);
    std::snprintf(rate, sizeof rate, "%s%.2f", k ? "," : "", 1e-9 * speeds[k]);
    sizes += size;
    rates += rate;
  }
  std::printf("footprint_mb=%s gb_per_s=%s\n", sizes.c_str(), rates.c_str());
}

}  // namespace

void add_bench_memory_command(CLI::App& bench) {
  auto [m, o] = add_subcommand<MemoryOptions>(
      bench, "memory",
      "Time one core's streaming speed against the data's size (where the caches end)");
  m->add_option("--sizes", o->sizes_mb, "Footprints to time [MB], increasing")
      ->delimiter(',')
      ->check(CLI::Range(0.01, 1e5));
  m->add_option("--repeats", o->repeats, "Timings per size (the best is reported)")
      ->capture_default_str()
      ->check(integer_in(1, 1000, "a repeat count"));
  m->callback([o] {
    if (!std::is_sorted(o->sizes_mb.begin(), o->sizes_mb.end()))
      throw InputError("--sizes: expected the footprints in increasing order");
    run_memory(*o);
  });
}

}  // namespace gs::cli
