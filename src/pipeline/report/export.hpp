#pragma once
// `grainsweep export`: the campaign's results as CSV tables and a JSON summary, read from the
// cache (nothing is computed). The files hold no wall-clock data, so two caches that computed
// the same campaign export byte-identical files.

#include <string>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/cache_store.hpp"
#include "pipeline/workflow/workflow.hpp"

namespace gs::pipeline {

struct ExportReport {
  std::vector<std::string> files;    ///< written, relative to the target directory
  std::vector<std::string> missing;  ///< labels of nodes not in the cache
};

ExportReport export_campaign(const Workflow& workflow, const Campaign& campaign, CacheStore& store,
                             const std::string& directory);

}  // namespace gs::pipeline
