#pragma once
// Reading a LAMMPS / LIGGGHTS state into a scene (`grainsweep import`, docs/scene-format.md,
// "Import"): a data file (atom_style granular or sphere: id type diameter density x y z), and
// optionally an atom dump (dump custom: positions, velocities, spins by column name) and the
// contact dumps of LIGGGHTS' compute pair/gran/local and wall/gran/local (dump local) with the
// shear history, which become the scene's tangential histories. The inverse of
// write_lammps_data (lammps_data.hpp): atom id = grainsweep id + 1 in both directions.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/json_reader.hpp"

namespace gs::io {

/// The keywords of compute pair/gran/local and wall/gran/local, in the order in which the
/// compute writes their columns whatever the order on its command line; with none given it
/// writes pos vel id force torque history contactArea.
const std::vector<std::string>& gran_local_keywords();
std::vector<std::string> default_gran_local_fields();

struct LammpsImport {
  std::string data_file;  ///< required
  std::string atom_dump;  ///< optional: overrides positions, velocities, spins (and radii)
  std::string pair_dump;  ///< optional: bead-bead shear histories
  std::string wall_dump;  ///< optional: bead-wall shear histories (and wall velocities)
  std::vector<std::string> pair_fields = default_gran_local_fields();
  std::vector<std::string> wall_fields = default_gran_local_fields();
  /// Wall name ("bottom" or "top") of each mesh index of the wall dump; empty: each contact
  /// goes to the wall its bead touches.
  std::vector<std::string> wall_meshes;
  std::optional<std::int64_t> timestep;  ///< dump snapshot to read; default: each dump's last
  std::optional<Real> bottom_y, top_y;   ///< wall planes; default: the data file's ylo, yhi
  /// Scene document the state goes into (material, time step, wall motion laws, steps,
  /// output...); its particles, box, wall positions and histories are replaced.
  Json base = Json::object();
};

struct ImportedScene {
  Json scene;                  ///< validated with parse_scene
  std::int64_t timestep = -1;  ///< the dumps' snapshot (-1: no dump)
  std::size_t beads = 0, pair_histories = 0, wall_histories = 0;
};

/// Errors name the file and line, the value found and what was expected.
ImportedScene import_lammps(const LammpsImport& options);

}  // namespace gs::io
