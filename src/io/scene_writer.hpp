#pragma once
// Writing a state back as a scene JSON with an explicit particle list (the inverse of
// parse_scene for the parts a scene describes), e.g. to keep a prepared packing as a file.

#include <string>

#include "dem/state/dem_state.hpp"
#include "io/json_reader.hpp"

namespace gs::io {

/// Walls are written as fixed at their current positions and velocities; the tangential
/// histories, external forces and force constraints are written too (scene_contacts.hpp).
Json scene_json(const dem::DemState& state, std::int64_t steps, int threads,
                const std::string& description);
void write_json_file(const std::string& path, const Json& document);

}  // namespace gs::io
