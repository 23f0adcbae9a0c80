#pragma once
// The Slurm commands the coordinator uses, and nothing else: sbatch to submit, squeue to see
// what is queued or running (including jobs that ended in the last MinJobAge seconds), scontrol
// to release a requeued job from its begin-time delay, scancel. No accounting database is needed
// (sacct is never called): a job's exit status comes from the record its script writes in the
// cache (slurm_job_script.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gs::pipeline {

struct SlurmSettings {
  std::string partition;           ///< --partition, empty: the cluster's default
  int cpus_per_task = 1;           ///< --cpus-per-task, also the node's stepper threads
  std::string time_limit;          ///< --time in Slurm's format, empty: the partition's default
  std::vector<std::string> extra;  ///< more sbatch arguments, passed as they are
  int max_jobs = 0;                ///< jobs queued or running at once; 0: no limit
  double poll_seconds = 30;        ///< between two looks at squeue and the cache
};

/// Seconds in a Slurm time limit ("90", "1:30", "2:00:00", "1-12", "1-12:00", "1-12:00:00"), 0
/// for "UNLIMITED" or "INFINITE"; throws gs::InputError naming --time for anything else.
long parse_slurm_time(const std::string& text);

/// Seconds before the time limit at which a job is warned (sbatch --signal=B:USR1@margin): half
/// the limit for short ones, a tenth (at least one minute, at most five) for longer ones. Slurm
/// checks limits about every 30 s, so the warning may come that much earlier.
long warning_margin(long limit_seconds);

struct SlurmJobState {
  std::string id, name, state, reason;
  /// Queued, running or finishing: the job is not over (its script may still run).
  bool active() const;
};

class SlurmClient {
 public:
  /// Submits; returns the job id, or throws gs::InputError with sbatch's message.
  std::string submit(const std::vector<std::string>& sbatch_args) const;
  /// Every job of this user that squeue knows about (also those ended recently), by id;
  /// nullopt when squeue fails (the controller is busy: try again later).
  std::optional<std::map<std::string, SlurmJobState>> jobs(std::string* error) const;
  /// Lets a pending job start now (a requeued job otherwise waits about two minutes).
  bool start_now(const std::string& id) const;
  bool cancel(const std::string& id) const;
};

/// True when sbatch is on PATH.
bool slurm_available();

}  // namespace gs::pipeline
