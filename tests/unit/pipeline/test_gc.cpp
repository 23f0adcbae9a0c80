// gc keeps exactly the entries the given campaigns reference; the limiter holds at one state.

#include <gtest/gtest.h>

#include <set>

#include "pipeline/report/gc.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

TEST(Gc, RemovesWhatNoGivenWorkflowReferences) {
  const std::string cache = test::fresh_dir("gc") + "/cache";
  json a = test::tiny_workflow();
  a["samples"]["stresses"] = {1e5};
  a["cycles"]["enabled"] = false;
  a["sweeps"][0]["amplitudes"] = {2e-7};
  a["sweeps"][0]["frequencies"]["count"] = 5;
  json b = a;
  b["analysis"]["peaks"]["fit_level"] = 0.8;

  test::Recorder ra, rb;
  const RunReport report = test::run_in_process(a, cache, ra, 2, /*max_dem_states=*/1);
  ASSERT_TRUE(report.complete());
  EXPECT_EQ(report.dem_states, 1);
  EXPECT_EQ(report.peak_dem_states, 1);
  ASSERT_TRUE(test::run_in_process(b, cache, rb).complete());
  // peaks, mode shapes, modes, layer, resonance modulus (no collapse with one stress)
  EXPECT_EQ(rb.ran.size(), 5u);

  const Campaign ca = expand(parse_workflow(a)), cb = expand(parse_workflow(b));
  std::set<std::string> keys_b;
  for (const NodeSpec& n : cb.nodes) keys_b.insert(n.key);
  CacheStore store(cache);
  const GcReport dry = collect_garbage(store, {cb}, true);
  EXPECT_EQ(dry.entries_removed, 5);  // a's entries of those five
  EXPECT_EQ(store.entry_keys().size(), ca.nodes.size() + 5);
  const GcReport r = collect_garbage(store, {cb}, false);
  EXPECT_EQ(r.entries_removed, 5);
  EXPECT_EQ(r.entries_kept, int(cb.nodes.size()));
  const auto left = store.entry_keys();
  EXPECT_EQ(std::set<std::string>(left.begin(), left.end()), keys_b);
  // Keeping both removes nothing more.
  EXPECT_EQ(collect_garbage(store, {ca, cb}, false).entries_removed, 0);
}

}  // namespace
}  // namespace gs::pipeline
