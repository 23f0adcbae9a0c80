#pragma once
// `grainsweep gc`: removes the cache entries (and checkpoints) that none of the given campaigns
// references, and whatever killed processes left in tmp/.

#include <cstdint>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

struct GcReport {
  int entries_kept = 0, entries_removed = 0, partials_removed = 0;
  std::uintmax_t bytes_freed = 0;
};

/// With `dry_run`, only counts. Call under the exclusive cache lock.
GcReport collect_garbage(CacheStore& store, const std::vector<Campaign>& keep, bool dry_run);

}  // namespace gs::pipeline
