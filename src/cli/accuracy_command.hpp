#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep bench accuracy [WORKFLOW] [--quick] [--cache DIR] [--to DIR]`: runs a workflow of
/// reference sweeps and their variants (pipeline/report/accuracy.hpp), then writes the table of
/// error against cost and its figure. Its last line is `omega1_error=E simulated_time_ratio=R`.
void add_accuracy_command(CLI::App& bench);

}  // namespace gs::cli
