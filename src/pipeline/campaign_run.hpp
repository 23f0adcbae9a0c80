#pragma once
// Running a validated campaign against a cache directory: creates the cache (only now, after
// validation), takes its exclusive lock, clears what killed runs left in tmp/, executes.

#include <string>

#include "pipeline/exec/executor.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::pipeline {

struct CacheOptions {
  std::string directory = "grainsweep-cache";
  bool wait = false;  ///< wait for another process's lock instead of failing
};

RunReport run_campaign(const LoadedWorkflow& w, const CacheOptions& cache,
                       const RunOptions& options, RunObserver& observer);

}  // namespace gs::pipeline
