#pragma once
// Computing one node into the cache: what the local executor, `grainsweep node` and the Slurm
// coordinator share. The node's entry lock is held from before its inputs are read until its
// entry is committed, so that no two processes (threads of one run, runs on one machine, jobs on
// a cluster) compute a node at the same time; whoever gets the lock second finds the entry
// cached and takes it from there.

#include <atomic>
#include <string>

#include "pipeline/exec/executor.hpp"

namespace gs::pipeline {

struct ComputeOptions {
  int threads = 1;  ///< stepper threads of a DEM stage
  const std::atomic<bool>* interrupt = nullptr;
  /// When another process holds the node's lock: wait for it (then usually find the node
  /// cached), or return at once with NodeOutcome::busy.
  bool wait_for_lock = true;
  std::string command = "run";  ///< for the lock's holder description
};

/// Runs node `k` of `campaign` (its inputs must be cached) and commits its entry. Calls
/// observer.started() when the stage starts, never finished() (the caller reports). Outcomes:
/// ran, cached (found valid once the lock was held), interrupted (stopped at a checkpoint, or
/// not started), busy, failed (with the error).
NodeReport compute_node(const Campaign& campaign, std::size_t k, CacheStore& store,
                        const ComputeOptions& options, RunObserver& observer);

/// The node called `name` (its label), or whose key is `name` or starts with it (at least 8 hex
/// digits, matching one node). Throws gs::InputError listing near labels when none matches.
std::size_t resolve_node(const Campaign& campaign, const std::string& name);

/// The current UTC time in ISO 8601 to the second, as YYYY-MM-DDThh:mm:ssZ.
std::string utc_now();

}  // namespace gs::pipeline
