// grainsweep status: the time estimate's rate comes from what the cached DEM nodes took, as
// their manifests record it, and from an assumed rate only where none is computed.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/report/status.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/artifact.hpp"
#include "pipeline/store/cache_store.hpp"
#include "pipeline/workflow/workflow_source.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

std::string printed(const Campaign& c, const CampaignStatus& s, double rate) {
  char* text = nullptr;
  std::size_t size = 0;
  std::FILE* out = ::open_memstream(&text, &size);
  print_status(out, c, s, rate, 2);
  std::fclose(out);
  std::string result(text, size);
  std::free(text);
  return result;
}

void commit_node(CacheStore& store, const NodeSpec& node, double wall, std::int64_t steps,
                 int threads, bool resumed) {
  const std::string staging = store.stage(node.key);
  write_artifact_file(staging + "/" + kDataFile, Artifact{});
  store.commit(staging, node.key,
               {{"label", node.label},
                {"wall_seconds", wall},
                {"threads", threads},
                {"dem_steps", steps},
                {"resumed", resumed}});
}

TEST(Status, TheRateIsTheOneTheCachedDemNodesRanAt) {
  const std::string dir = test::fresh_dir("StatusRate");
  const LoadedWorkflow w =
      load_campaign(test::write_json(dir + "/tiny.json", test::one_stress_workflow(3)));
  CacheStore store(dir + "/cache");
  store.open(CacheAccess::write);

  CampaignStatus s = campaign_status(w.campaign, store);
  EXPECT_EQ(s.measured_nodes, 0);
  std::string text = printed(w.campaign, s, 0);
  EXPECT_NE(text.find("at 2e+07 bead-steps/s per core (assumed: no DEM node computed yet)"),
            std::string::npos)
      << text;

  std::vector<const NodeSpec*> dem;
  for (const NodeSpec& n : w.campaign.nodes)
    if (n.dem()) dem.push_back(&n);
  ASSERT_GE(dem.size(), 3u);
  commit_node(store, *dem[0], 2.0, 1000, 1, false);
  commit_node(store, *dem[1], 1.0, 500, 2, false);  // two threads: two core-seconds
  commit_node(store, *dem[2], 0.5, 800, 1, true);   // resumed: its wall time is a part only
  s = campaign_status(w.campaign, store);
  EXPECT_EQ(s.measured_nodes, 2);
  EXPECT_EQ(s.measured_bead_steps, 1000 * dem[0]->beads + 500 * dem[1]->beads);
  EXPECT_DOUBLE_EQ(s.measured_core_seconds, 4.0);
  const double rate = double(s.measured_bead_steps) / 4.0;
  char expected[128];
  std::snprintf(expected, sizeof expected,
                "at %.3g bead-steps/s per core (as measured over the 2 computed DEM nodes)", rate);
  text = printed(w.campaign, s, 0);
  EXPECT_NE(text.find(expected), std::string::npos) << text;
  // A rate given on the command line wins.
  text = printed(w.campaign, s, 1e6);
  EXPECT_NE(text.find("at 1e+06 bead-steps/s per core (as given)"), std::string::npos) << text;
}

}  // namespace
}  // namespace gs::pipeline
