#pragma once
// Running a validated campaign against a cache directory: checks the directory and creates the
// cache (only now, after validation), shares its lock with other runs and nodes (gc waits),
// clears what killed processes left in tmp/, executes. Several runs may share one cache: each
// node is computed by whoever takes its entry lock first, and the others wait for it.

#include <string>

#include "pipeline/exec/executor.hpp"
#include "pipeline/exec/slurm_executor.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::pipeline {

struct CacheOptions {
  std::string directory = "grainsweep-cache";
  bool wait = false;  ///< wait for gc's exclusive lock instead of failing
};

RunReport run_campaign(const LoadedWorkflow& w, const CacheOptions& cache,
                       const RunOptions& options, RunObserver& observer);

/// The same on a Slurm cluster: this process coordinates, sbatch jobs compute the DEM nodes.
RunReport run_campaign_on_slurm(const LoadedWorkflow& w, const CacheOptions& cache,
                                const SlurmRunOptions& options, RunObserver& observer);

}  // namespace gs::pipeline
