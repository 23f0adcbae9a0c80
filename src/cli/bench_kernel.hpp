#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep bench kernel`: the pair-force kernel alone, for each combination of contact terms,
/// on one and the same frozen candidate list of the packed scene.
void add_bench_kernel_command(CLI::App& bench);

}  // namespace gs::cli
