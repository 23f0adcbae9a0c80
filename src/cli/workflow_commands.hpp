#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep validate`, `status`, `export` and `gc`: the workflow commands that run no DEM.
void add_workflow_commands(CLI::App& app);

}  // namespace gs::cli
