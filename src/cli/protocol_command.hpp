#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep protocol prepare|cycles|sweep`: the paper's stages one at a time, on a sample kept
/// as an HDF5 checkpoint between calls.
void add_protocol_command(CLI::App& app);

}  // namespace gs::cli
