#pragma once
// The batch script every node job runs (written once per cache as slurm/node-job.sh):
//   node-job.sh GRAINSWEEP WORKFLOW KEY CACHE THREADS
// It runs `grainsweep node` in the background and forwards Slurm's signals to it: SIGTERM
// (scancel, or the time limit itself) and SIGUSR1 (sbatch --signal=B:USR1@margin, the warning
// before the limit). Both make the node stop at its next boundary, after a checkpoint, with exit
// 130. When the warning came first, the script requeues its own job (scontrol requeue: the same
// job id, which resumes from the checkpoint); otherwise the coordinator resubmits. Before it
// ends it records, atomically, slurm/exits/<job id>.json: {"job", "key", "exit", "start",
// "end" (epoch seconds), "host", "restart" (SLURM_RESTART_COUNT), "requeued"} -- the exit status
// that squeue forgets and sacct only knows with an accounting database -- and the same as
// <job id>.r<restart>.json, one per run of a requeued job.

#include <string>

namespace gs::pipeline {

/// The script's text.
std::string node_job_script();

}  // namespace gs::pipeline
