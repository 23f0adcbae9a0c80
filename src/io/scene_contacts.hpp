#pragma once
// The scene fields that refer to beads by id (docs/scene-format.md): initial tangential
// histories of bead-bead and bead-wall contacts, constant external forces, and force
// constraints. Parsed after the particles, written back from a state by scene_json.

#include "dem/state/dem_state.hpp"
#include "io/json_reader.hpp"

namespace gs::io {

/// Reads "tangential_history", "external_forces" and "force_constraints" of the scene root
/// (each optional) into s; errors name the JSON path, the value and what was expected.
void parse_bead_references(JsonReader& root, dem::DemState& s);

/// The same fields from a state (only those that are not empty), into a scene document.
void write_bead_references(const dem::DemState& s, Json& document);

/// The name a scene uses for a wall side ("bottom", "top").
const char* wall_name(int side);

}  // namespace gs::io
