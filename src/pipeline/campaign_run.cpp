#include "pipeline/campaign_run.hpp"

#include "pipeline/store/cache_lock.hpp"

namespace gs::pipeline {

namespace {

template <class Execute>
RunReport with_open_cache(const CacheOptions& cache, RunObserver& observer, Execute&& execute) {
  CacheStore store(cache.directory);
  store.warn = [&observer](const std::string& text) { observer.warning(text); };
  store.open(CacheAccess::write);
  CacheLock lock(cache.directory, CacheLock::Mode::shared, cache.wait, "run");
  store.clean_tmp();
  return execute(store);
}

}  // namespace

RunReport run_campaign(const LoadedWorkflow& w, const CacheOptions& cache,
                       const RunOptions& options, RunObserver& observer) {
  return with_open_cache(cache, observer, [&](CacheStore& store) {
    return execute(w.campaign, store, options, observer);
  });
}

RunReport run_campaign_on_slurm(const LoadedWorkflow& w, const CacheOptions& cache,
                                const SlurmRunOptions& options, RunObserver& observer) {
  return with_open_cache(cache, observer, [&](CacheStore& store) {
    return execute_on_slurm(w.campaign, store, options, observer);
  });
}

}  // namespace gs::pipeline
