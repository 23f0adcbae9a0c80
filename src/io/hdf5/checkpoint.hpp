#pragma once
// Checkpoints: the whole dynamical state of a DemState in a private, versioned HDF5 schema
// (docs/checkpoint-format.md). A state read back steps bitwise identically to the one written:
// run N steps == run k, checkpoint, resume, run N - k.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "dem/state/dem_state.hpp"

namespace gs::io {

/// Schema version written to and required from the root attribute "schema_version".
inline constexpr std::int64_t kCheckpointSchemaVersion = 2;

/// Writes `state` to `path` atomically (via "<path>.tmp" and a rename, so an existing file at
/// `path` survives any failure). `extra` is protocol-level state (a progress counter, a stage
/// name) stored as the JSON text of the root attribute "extra". Throws InputError when the
/// state's arrays are inconsistent (see check_state_layout) or the file cannot be written.
void write_checkpoint(const std::string& path, const dem::DemState& state,
                      const nlohmann::json& extra = {});

/// Reads a checkpoint written by write_checkpoint. A missing, truncated or corrupt file (every
/// stored byte is covered by an HDF5 checksum), another schema version, or an inconsistent
/// state throws InputError naming the file and the object. `extra`, when given, receives the
/// stored JSON (null when none was written).
dem::DemState read_checkpoint(const std::string& path, nlohmann::json* extra = nullptr);

}  // namespace gs::io
