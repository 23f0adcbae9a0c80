#pragma once
// What a campaign costs and how far it is: every node with its state in the cache, its key
// prefix and its estimated DEM steps, and the totals.

#include <cstdio>
#include <string>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

enum class NodeState { cached, corrupt, partial, pending };
const char* to_string(NodeState state);

struct NodeStatus {
  NodeState state = NodeState::pending;
  std::string detail;  ///< for partial nodes: the checkpoint's position; for corrupt: why
};

struct CampaignStatus {
  std::vector<NodeStatus> nodes;
  std::int64_t total_steps = 0, total_bead_steps = 0;
  std::int64_t remaining_steps = 0, remaining_bead_steps = 0;
  /// The costliest chain of nodes still to run (each waits for its inputs): no number of
  /// threads or cluster jobs finishes the campaign faster than this many bead-steps take.
  std::int64_t remaining_chain_bead_steps = 0;
  std::int64_t stored_values = 0;  ///< doubles the sweeps will keep in the cache
  /// What the cached DEM nodes took, as their manifests record it (resumed nodes left out: their
  /// wall time is that of the last part only): bead-steps, and wall seconds x stepper threads.
  std::int64_t measured_bead_steps = 0;
  double measured_core_seconds = 0;
  int measured_nodes = 0;
  int count(NodeState s) const;
};

/// Bead-steps per second per core assumed where nothing is measured: a 1000-bead sweep ran at
/// 2.1e7 to 2.9e7 on one core of the development machine (AMD EPYC, AVX-512), a 4100-bead
/// `bench run` at 3.1e7.
inline constexpr double kDefaultBeadStepRate = 2e7;

/// A partial node's progress.json as a phrase: "checkpoint after 3/8 frequencies, t = ... s".
std::string describe_progress(const nlohmann::json& progress);

/// Reads the cache without changing it (a corrupt entry is reported, not removed).
CampaignStatus campaign_status(const Campaign& c, const CacheStore& store);

/// `rate`: bead-steps per second per core used for the time estimate; 0: the rate the cached DEM
/// nodes of this campaign were computed at, or kDefaultBeadStepRate where none are.
void print_status(std::FILE* out, const Campaign& c, const CampaignStatus& s, double rate,
                  int threads);

}  // namespace gs::pipeline
