#pragma once
// A prepared sample from a file: a checkpoint (HDF5, docs/checkpoint-format.md) or a scene
// (JSON, docs/scene-format.md), told apart by the name's ".json" ending.

#include <nlohmann/json.hpp>

#include <string>

#include "dem/state/dem_state.hpp"

namespace gs::io {

/// Whether `path` names a scene (".json") rather than a checkpoint.
bool is_scene_file(const std::string& path);

/// `extra` (if given) gets a checkpoint's protocol-level record, or null for a scene.
dem::DemState read_sample_file(const std::string& path, nlohmann::json* extra = nullptr);

}  // namespace gs::io
