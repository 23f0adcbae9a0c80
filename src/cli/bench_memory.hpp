#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep bench memory`: one core's streaming speed against the size of the data it sweeps
/// again and again, from what fits a core's caches to what only memory holds. A stepper's force
/// pass sweeps its data once a step (`bench run` prints how much); where that falls past the knee
/// of this curve, every step fetches it from memory again and the speed per bead drops.
void add_bench_memory_command(CLI::App& bench);

}  // namespace gs::cli
