#pragma once
// The scene format: one small DEM system described completely in JSON (docs/scene-format.md).

#include <cstdint>
#include <string>

#include "dem/state/dem_state.hpp"
#include "io/json_reader.hpp"

namespace gs::io {

struct SceneOutput {
  std::string directory;     ///< CSV files go here; empty: no files
  std::int64_t every = 0;    ///< write every k steps (0: only the first and last state)
  bool particles = true;     ///< particles.csv: per-bead state
  bool walls = true;         ///< walls.csv: wall positions, forces, stresses
  bool contacts = false;     ///< contacts.csv: per-contact overlap, forces, history, slipping
  bool bead_forces = false;  ///< bead_forces.csv: per-bead contact force and torque sums
};

struct Scene {
  std::string description;
  dem::DemState state;
  std::int64_t steps = 0;
  int threads = 1;
  SceneOutput output;
};

/// Parses and validates a scene; errors name the JSON path, the value and what was expected.
Scene parse_scene(const Json& document);
/// Reads a file and parses it (a parse error names the file, line and column).
Scene load_scene(const std::string& file);
Json read_json_file(const std::string& file);

/// Motion law of one wall axis; `position` is the wall's current coordinate on that axis, the
/// default start or base of prescribed laws. `t0` is the time the law starts.
dem::MotionLaw parse_motion(JsonReader& reader, Real position, Real t0, bool allow_servo);

}  // namespace gs::io
