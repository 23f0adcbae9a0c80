#pragma once
// Export of a state as a LAMMPS/LIGGGHTS data file (atom_style sphere), so the reference code can
// run exactly the same beads (benchmarks/liggghts).

#include <string>

#include "dem/state/dem_state.hpp"

namespace gs::io {

/// Columns per atom: id type diameter density x y z, then a Velocities section (vx vy vz wx wy wz).
/// Atom ids are the beads' ids + 1 (LAMMPS counts from 1; lammps_import.hpp reads them back).
/// The y extent is the walls' span (LIGGGHTS places its wall/gran planes there); x and z are the
/// periodic box. All in SI units (LIGGGHTS' `units si`).
void write_lammps_data(const std::string& path, const dem::DemState& state);

}  // namespace gs::io
