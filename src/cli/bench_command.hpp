#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep bench prepare|run|kernel|export-lammps`: the stepper benchmark on a dense packed
/// scene.
void add_bench_command(CLI::App& app);

}  // namespace gs::cli
