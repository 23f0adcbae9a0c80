#pragma once
// DEM states and artifacts in cache entries and partial directories.

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

#include "dem/state/dem_state.hpp"
#include "pipeline/store/artifact.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

inline constexpr const char* kDataFile = "data.h5";
inline constexpr const char* kStateFile = "state.h5";
inline constexpr const char* kSnapshotFile = "snapshot.h5";
inline constexpr const char* kCheckpointFile = "checkpoint.h5";
inline constexpr const char* kProgressFile = "progress.json";

/// The final state stored in a (valid) entry.
dem::DemState load_entry_state(const CacheStore& store, const std::string& key);
/// The artifact stored in a (valid) entry.
Artifact load_entry_artifact(const CacheStore& store, const std::string& key);

struct Checkpoint {
  dem::DemState state;
  nlohmann::json extra;
};

/// Writes partial/<key>/checkpoint.h5 (atomically) and a small progress.json beside it that
/// `status` reads without opening the state. The checkpoint's record also holds which pair
/// kernel and build wrote it (`computed_with`).
void save_checkpoint(const CacheStore& store, const std::string& key, const dem::DemState& state,
                     const nlohmann::json& extra, const nlohmann::json& progress);

/// The node's checkpoint, or nullopt when there is none. An unreadable or corrupt checkpoint is
/// reported through `warn`, removed with the rest of the partial directory, and treated as none;
/// so is one written with another pair pass (scalar against vector lanes) or build: they may
/// round differently, and a resume across them would give neither one's bits.
std::optional<Checkpoint> load_checkpoint(const CacheStore& store, const std::string& key,
                                          const std::function<void(const std::string&)>& warn);

/// What a checkpoint records of the process that wrote it, as far as it can change bits: the
/// pair pass (vector lanes, AVX2 or AVX-512 alike, or scalar), the target flags, the build type.
nlohmann::json kernel_identity();

/// progress.json of a partial node, or null.
nlohmann::json read_progress(const CacheStore& store, const std::string& key);

}  // namespace gs::pipeline
