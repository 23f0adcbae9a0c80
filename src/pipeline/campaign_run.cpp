#include "pipeline/campaign_run.hpp"

#include "pipeline/store/cache_lock.hpp"

namespace gs::pipeline {

RunReport run_campaign(const LoadedWorkflow& w, const CacheOptions& cache,
                       const RunOptions& options, RunObserver& observer) {
  CacheStore store(cache.directory);
  store.create();
  CacheLock lock(cache.directory, CacheLock::Mode::exclusive, cache.wait, "run");
  store.clean_tmp();
  store.warn = [&observer](const std::string& text) { observer.warning(text); };
  return execute(w.campaign, store, options, observer);
}

}  // namespace gs::pipeline
