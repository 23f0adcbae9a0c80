#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep run [WORKFLOW] [--cache DIR] [--threads N]`: runs a campaign (the embedded
/// workflows/demo.json without WORKFLOW), reusing every node already in the cache.
void add_run_command(CLI::App& app);

}  // namespace gs::cli
