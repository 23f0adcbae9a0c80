#pragma once
// What the Slurm coordinator keeps in the cache (slurm/), so that a restarted coordinator, or
// one on another login node, finds the jobs an earlier one submitted:
//   slurm/nodes/<key>.json   {"key", "label", "jobs": [{"id", "submitted"}]} (epoch seconds)
//   slurm/exits/<id>.json    written by the job's script (slurm_job_script.hpp)
//   slurm/logs/gs-<key[0:16]>.<id>.out|err   the job's output (appended across requeues)
//   slurm/node-job.sh, slurm/workflows/<sha[0:16]>/<name>.json   what the jobs run
// Every file is written atomically (temporary name, then rename).

#include <optional>
#include <string>
#include <vector>

#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

struct SubmittedJob {
  std::string id;
  double submitted = 0;  ///< epoch seconds
};

struct JobExit {
  std::string job, key, host;
  int exit = -1;
  double start = 0, end = 0;  ///< epoch seconds
  int restart = 0;            ///< SLURM_RESTART_COUNT of the run that wrote it
  bool requeued = false;      ///< the script requeued its job after writing this
};

/// "gs-" and the first 16 hex digits of the key: the job name, unique within a campaign.
std::string slurm_job_name(const std::string& key);

std::string slurm_dir(const CacheStore& store);
std::vector<SubmittedJob> read_submitted_jobs(const CacheStore& store, const std::string& key);
void record_submitted_job(const CacheStore& store, const std::string& key, const std::string& label,
                          const SubmittedJob& job);
std::optional<JobExit> read_job_exit(const CacheStore& store, const std::string& id);
/// Every run of a job (one more per requeue), in order.
std::vector<JobExit> read_job_runs(const CacheStore& store, const std::string& id);
/// The job's log file ("out" or "err").
std::string job_log(const CacheStore& store, const std::string& key, const std::string& id,
                    const char* stream);
/// The last `lines` lines of a file ("" when absent).
std::string file_tail(const std::string& path, int lines);

/// Writes `text` to `path` atomically (creating its directory).
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace gs::pipeline
