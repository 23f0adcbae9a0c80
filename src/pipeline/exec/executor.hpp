#pragma once
// Execution of a campaign as a oneTBB flow graph that mirrors the expansion: one gate and one
// work node per campaign node, one edge per dependency. Edges carry artifact keys (with the
// sending node's index); stages read their inputs from the cache by key, never from memory.
//
//   input_node (fires once) -> gate(roots)
//   gate(k): multifunction_node, serial; collects one message per input, then either reports
//            the cached entry to the consumers, or skips (an input failed), or sends k on
//   DEM nodes:      gate(k) -> one priority queue -> reserving join <- token pool (L tokens)
//                          -> dem work: compute_node (entry lock, stage, commit), returns its
//                             token to the pool, then sends k's result to done(k)
//   analysis nodes: gate -> work(k), serial
//   work(k) or done(k), gate(k) -> gate(consumer) for every consumer
// The queue hands a free token to the waiting DEM node that heads the longest chain of DEM work
// (estimated bead-steps of the node and of its longest chain of consumers): started last, the
// longest node would set the campaign's wall time alone.
// The token pool is the limiter: at most L DEM states are alive at once, each stepped by
// `stepper_threads` threads, with L * stepper_threads <= threads. The graph runs inside a
// task_arena of `threads` slots and is driven from the input_node inside wait_for_all, so it
// cannot stall waiting for a worker.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/stages/stage.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

/// busy: another process holds the node's entry lock (it is being computed elsewhere).
enum class NodeOutcome { pending, cached, ran, interrupted, failed, skipped, busy };
const char* to_string(NodeOutcome outcome);

struct NodeReport {
  NodeOutcome outcome = NodeOutcome::pending;
  double wall_seconds = 0;
  std::int64_t steps = 0;
  bool resumed = false;
  std::string error;
  std::string note;  ///< shown after the node in the summary (e.g. the Slurm job ids)
};

/// Observer of a run (the CLI prints; tests record). Calls may come from several threads.
struct RunObserver {
  virtual ~RunObserver() = default;
  virtual void started(const NodeSpec&, bool /*dem*/) {}
  virtual void progress(const NodeSpec&, const NodeProgress&) {}
  virtual void finished(const NodeSpec&, const NodeReport&) {}
  virtual void warning(const std::string&) {}
  /// Something an executor did with a node, e.g. tag "submit", text "job 1234".
  virtual void event(const NodeSpec&, const std::string& /*tag*/, const std::string& /*text*/) {}
};

struct RunOptions {
  int threads = 0;          ///< total; 0: all cores
  int stepper_threads = 1;  ///< threads per DEM stepper
  int max_dem_states = 0;   ///< 0: threads / stepper_threads
  const std::atomic<bool>* interrupt = nullptr;
};

struct RunReport {
  std::vector<NodeReport> nodes;  ///< indexed like Campaign::nodes
  int threads = 0, stepper_threads = 0, dem_states = 0;
  int peak_dem_states = 0;  ///< measured: the most DEM stages that were running at once
  double wall_seconds = 0;
  std::string executor;  ///< for the summary's first line; empty: the local thread layout
  int count(NodeOutcome outcome) const;
  bool complete() const;  ///< every node ran or was cached
};

RunReport execute(const Campaign& campaign, CacheStore& store, const RunOptions& options,
                  RunObserver& observer);

/// The worker count `threads = 0` stands for.
int default_threads();

}  // namespace gs::pipeline
