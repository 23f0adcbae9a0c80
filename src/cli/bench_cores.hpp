#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep bench cores`: the time a cache line takes to go from one CPU to another and back,
/// for every pair of the listed CPUs. The stepper's threads share the beads at their runs'
/// boundaries every step, so this latency sets what a second thread can gain; on a virtual
/// machine it changes when the host moves the vCPUs.
void add_bench_cores_command(CLI::App& bench);

}  // namespace gs::cli
