#pragma once
// A campaign on a Slurm cluster: this process is the coordinator; every DEM node whose inputs
// are cached becomes one sbatch job that runs `grainsweep node` on it (slurm_job_script.hpp),
// and nodes without DEM steps (packing, all analysis) run here, between two polls.
//
// Dependencies go through the cache, by polling, not through sbatch --dependency=afterok: a node
// is submitted only once its inputs are committed entries, so a cached node never costs a job,
// a resubmitted or requeued input never leaves a dependant waiting on a dead job id, a failed
// input never leaves dependants pending forever (afterok would, as DependencyNeverSatisfied),
// and the queue holds only runnable jobs (a 463-node campaign need not fit MaxSubmitJobs).
// Each poll is one squeue call for all jobs and a stat of the cache's entries.
//
// Restartable: a job's id is recorded in the cache when it is submitted (and its name is
// gs-<key[0:16]>), so a coordinator started again leaves queued and running jobs alone and
// submits only what is missing. A job that stopped at its checkpoint (time limit, scancel,
// preemption) is requeued by its script or resubmitted here; a job that failed is resubmitted
// once, and a node failing twice is reported with its stderr tail and not tried again; its
// dependants are skipped and every other node goes on. A node whose jobs stop twice in a row
// without a new checkpoint (a --time shorter than one checkpoint interval) is reported too.

#include <atomic>
#include <string>

#include "pipeline/exec/executor.hpp"
#include "pipeline/exec/slurm_client.hpp"

namespace gs::pipeline {

struct SlurmRunOptions {
  SlurmSettings slurm;
  std::string grainsweep_binary;  ///< absolute path, the same on the compute nodes
  std::string workflow_text;      ///< the workflow as loaded: the jobs read a copy in the cache
  std::string workflow_name;      ///< the copy's file name (its stem names the campaign)
  const std::atomic<bool>* interrupt = nullptr;
};

/// Runs `campaign` through Slurm into `store` (opened for writing, its lock shared). Events
/// (submit, requeue, resubmit, FAILED with the stderr tail) go to observer.event().
RunReport execute_on_slurm(const Campaign& campaign, CacheStore& store,
                           const SlurmRunOptions& options, RunObserver& observer);

}  // namespace gs::pipeline
