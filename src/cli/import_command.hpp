#pragma once

#include <CLI/CLI.hpp>

namespace gs::cli {

/// `grainsweep import liggghts|lammps`: a LAMMPS / LIGGGHTS state (data file, atom dump, contact
/// dumps with shear history) as a scene JSON (io/lammps_import.hpp).
void add_import_command(CLI::App& app);

}  // namespace gs::cli
