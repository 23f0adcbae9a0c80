#pragma once
// The contract between the executor and the stages: a stage reads its inputs from the cache by
// key, writes its output files into a staging directory, and may checkpoint into the node's
// partial directory. It never sees another node's in-memory state.

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

struct NodeProgress {
  double fraction = 0;          ///< of the node's planned work, in [0, 1]
  Real simulated_time = 0;      ///< of the node so far [s]
  double steps_per_second = 0;  ///< recent DEM throughput
  std::string phase;            ///< e.g. "compaction", "omega 3/12"
};

struct StageEnv {
  CacheStore& store;
  int threads = 1;  ///< stepper threads for a DEM stage
  /// Set (by the SIGINT handler) to stop at the next step boundary after a checkpoint.
  const std::atomic<bool>* interrupt = nullptr;
  std::function<void(const NodeProgress&)> progress;
  std::function<void(const std::string&)> warn;
  bool interrupted() const { return interrupt && interrupt->load(std::memory_order_relaxed); }
};

enum class StageStatus { completed, interrupted };

struct StageResult {
  StageStatus status = StageStatus::completed;
  std::int64_t steps = 0;  ///< DEM steps taken in this call
  bool resumed = false;    ///< continued from a checkpoint
};

/// Runs node `index` of `campaign`, writing its entry files into `staging`.
StageResult run_stage(const Campaign& campaign, std::size_t index, StageEnv& env,
                      const std::string& staging);

}  // namespace gs::pipeline
