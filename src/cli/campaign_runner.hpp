#pragma once
// A validated campaign run on this machine the way `grainsweep run` runs it: progress lines on
// stdout, the first SIGINT or SIGTERM stops every node at a checkpoint, then the summary.

#include <functional>
#include <string>

#include "pipeline/campaign_run.hpp"

namespace gs::cli {

struct LocalRun {
  pipeline::RunReport report;
  int signal_exit = 0;  ///< 128 + the signal that stopped the run (130, 143); 0 when none did
};

/// `why` says, after a signal, what the stop is waiting for (default: the campaign's name).
LocalRun run_here(const pipeline::LoadedWorkflow& w, const pipeline::CacheOptions& cache,
                  const pipeline::RunOptions& options, double progress_interval, bool quiet,
                  std::function<std::string()> why = {});

}  // namespace gs::cli
