#include "pipeline/stages/state_files.hpp"

#include <filesystem>
#include <fstream>

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/checkpoint.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;

dem::DemState load_entry_state(const CacheStore& store, const std::string& key) {
  return io::read_checkpoint(store.entry_dir(key) + "/" + kStateFile);
}

Artifact load_entry_artifact(const CacheStore& store, const std::string& key) {
  return read_artifact_file(store.entry_dir(key) + "/" + kDataFile);
}

nlohmann::json kernel_identity() {
  const BuildInfo& b = build_info();
  // Every pair pass is one source over lane sets of width 1, 4 and 8, and they give the same
  // bits (tests/unit/dem/test_pair_kernel.cpp): the instruction set the CPU has does not enter.
  // Another build may contract products and sums differently.
  return {{"pair_kernel", "lanes"}, {"arch_flags", b.arch_flags}, {"build_type", b.build_type}};
}

void save_checkpoint(const CacheStore& store, const std::string& key, const dem::DemState& state,
                     const nlohmann::json& extra, const nlohmann::json& progress) {
  const std::string dir = store.partial_dir(key);
  fs::create_directories(dir);
  nlohmann::json record = extra;
  record["computed_with"] = kernel_identity();
  io::write_checkpoint(dir + "/" + kCheckpointFile, state, record);
  io::write_text_atomically(dir + "/" + kProgressFile, progress.dump() + '\n');
}

std::optional<Checkpoint> load_checkpoint(const CacheStore& store, const std::string& key,
                                          const std::function<void(const std::string&)>& warn) {
  const std::string path = store.partial_dir(key) + "/" + kCheckpointFile;
  if (!fs::exists(path)) return std::nullopt;
  try {
    Checkpoint c;
    c.state = io::read_checkpoint(path, &c.extra);
    if (!c.extra.is_object())
      throw InputError(msg(path, ": the checkpoint has no progress record"));
    // A checkpoint without the record predates it and resumes as before.
    if (c.extra.contains("computed_with") && c.extra.at("computed_with") != kernel_identity())
      throw InputError(msg(path, " was written by ", c.extra.at("computed_with").dump(),
                           ", this process is ", kernel_identity().dump()));
    return c;
  } catch (const InputError& e) {
    if (warn) warn(msg("checkpoint ", path, " is unusable (", e.what(), "); the node restarts"));
    store.remove_partial(key);
    return std::nullopt;
  }
}

nlohmann::json read_progress(const CacheStore& store, const std::string& key) {
  std::ifstream in(store.partial_dir(key) + "/" + kProgressFile);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

}  // namespace gs::pipeline
