#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep node WORKFLOW KEY-or-LABEL [--cache DIR] [--threads N]`: computes exactly one node
/// of a campaign (what a Slurm job runs). Exit status: 0 done (or already cached), 130 stopped at
/// a checkpoint (SIGINT, SIGTERM or SIGUSR1), 75 being computed by another process, 4 an input
/// is not cached yet, 2 bad input, 1 the node failed.
void add_node_command(CLI::App& app);

}  // namespace gs::cli
