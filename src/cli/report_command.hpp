#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep report [WORKFLOW] --to DIR [--cache DIR] [--python PY]`: the paper's figures,
/// report.md and the comparison with the paper, from the cache (pipeline/report/report.hpp).
void add_report_command(CLI::App& app);

}  // namespace gs::cli
