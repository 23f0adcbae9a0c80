#pragma once
// `grainsweep run --executor slurm` and its options (docs/cluster.md).

#include <CLI/CLI.hpp>

#include <string>

#include "pipeline/exec/slurm_executor.hpp"

namespace gs::cli {

struct ExecutorChoice {
  std::string executor = "local";  ///< local | slurm
  pipeline::SlurmSettings slurm;
};

/// Adds --executor, --partition, --cpus-per-task, --time, --sbatch-arg, --max-jobs and
/// --poll-interval to `run`.
void add_executor_options(CLI::App* run, ExecutorChoice& choice);

/// What the coordinator needs besides the settings: the binary the jobs run and a copy of the
/// workflow (`workflow_file`, or the embedded demo when empty).
pipeline::SlurmRunOptions slurm_run_options(const ExecutorChoice& choice,
                                            const std::string& workflow_file);

}  // namespace gs::cli
