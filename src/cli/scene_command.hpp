#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep scene [FILE] [--threads N]`: runs one scene (the embedded default without FILE).
void add_scene_command(CLI::App& app);

}  // namespace gs::cli
