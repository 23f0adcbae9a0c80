// Expansion and Merkle keys: which keys a parameter change touches.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/workflow/parse_workflow.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

std::map<std::string, std::string> keys_by_label(const json& doc) {
  std::map<std::string, std::string> out;
  for (const NodeSpec& n : expand(parse_workflow(doc)).nodes) out[n.label] = n.key;
  return out;
}

std::set<std::string> changed(const std::map<std::string, std::string>& a,
                              const std::map<std::string, std::string>& b) {
  std::set<std::string> out;
  for (const auto& [label, key] : b)
    if (!a.count(label) || a.at(label) != key) out.insert(label);
  return out;
}

TEST(CampaignKeys, KeyIsTheHashOfTheCanonicalRecord) {
  // Written out by hand: sorted keys, no spaces, shortest doubles.
  const std::string record =
      R"({"inputs":["ab","cd"],"kind":"peaks","params":{"a":0.5,"b":[1,2]},"schema":1,"version":4})";
  json params = json::object();
  params["b"] = {1, 2};
  params["a"] = 0.5;
  EXPECT_EQ(node_key(StageKind::peaks, params, {"ab", "cd"}), sha256_hex(record));
  EXPECT_NE(node_key(StageKind::peaks, params, {"cd", "ab"}), sha256_hex(record));
}

TEST(CampaignKeys, ExpansionHasTheDocumentedNodes) {
  const Campaign c = expand(parse_workflow(test::tiny_workflow()));
  std::map<StageKind, int> count;
  for (const NodeSpec& n : c.nodes) ++count[n.kind];
  // 1 seed, 2 stresses, 2 amplitudes, 1 friction value.
  EXPECT_EQ(count[StageKind::packing], 1);
  EXPECT_EQ(count[StageKind::preparation], 2);
  EXPECT_EQ(count[StageKind::compression], 2);
  EXPECT_EQ(count[StageKind::shear], 2);
  EXPECT_EQ(count[StageKind::moduli], 2);
  EXPECT_EQ(count[StageKind::moduli_vs_stress], 1);
  EXPECT_EQ(count[StageKind::sweep], 4);
  EXPECT_EQ(count[StageKind::spectrum], 4);
  EXPECT_EQ(count[StageKind::peaks], 4);
  EXPECT_EQ(count[StageKind::mode_tracking], 2);
  EXPECT_EQ(count[StageKind::layer_stats], 2);
  EXPECT_EQ(count[StageKind::hertz_collapse], 1);
  EXPECT_EQ(count[StageKind::mode_shapes], 4);
  EXPECT_EQ(count[StageKind::resonance_modulus], 2);
  EXPECT_EQ(c.nodes.size(), 33u);
  std::set<std::string> keys;
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    EXPECT_EQ(c.nodes[k].key.size(), 64u);
    keys.insert(c.nodes[k].key);
    for (std::size_t in : c.nodes[k].inputs) EXPECT_LT(in, k) << "not topological";
  }
  EXPECT_EQ(keys.size(), c.nodes.size());
}

TEST(CampaignKeys, AnalysisParameterChangesOnlyAnalysisKeys) {
  json doc = test::tiny_workflow();
  const auto before = keys_by_label(doc);
  doc["analysis"]["peaks"]["min_relative_prominence"] = 0.2;
  const auto after = keys_by_label(doc);
  const std::set<std::string> expected = {"peaks/main/s3/100kPa/A=2e-07/mu=0.22",
                                          "peaks/main/s3/100kPa/A=2e-06/mu=0.22",
                                          "peaks/main/s3/400kPa/A=2e-07/mu=0.22",
                                          "peaks/main/s3/400kPa/A=2e-06/mu=0.22",
                                          "modes/main/s3/100kPa/mu=0.22",
                                          "modes/main/s3/400kPa/mu=0.22",
                                          "layer/main/s3/100kPa/mu=0.22",
                                          "layer/main/s3/400kPa/mu=0.22",
                                          "resonance-modulus/main/s3/100kPa/mu=0.22",
                                          "resonance-modulus/main/s3/400kPa/mu=0.22",
                                          "mode-shapes/main/s3/100kPa/A=2e-07/mu=0.22",
                                          "mode-shapes/main/s3/100kPa/A=2e-06/mu=0.22",
                                          "mode-shapes/main/s3/400kPa/A=2e-07/mu=0.22",
                                          "mode-shapes/main/s3/400kPa/A=2e-06/mu=0.22",
                                          "collapse/s3/mu=0.22"};
  EXPECT_EQ(changed(before, after), expected);
}

TEST(CampaignKeys, OneAmplitudeChangesOnlyItsSweepAndWhatDependsOnIt) {
  json doc = test::tiny_workflow();
  const auto before = keys_by_label(doc);
  doc["sweeps"][0]["amplitudes"] = {2e-7, 3e-6};
  const auto after = keys_by_label(doc);
  std::set<std::string> expected;
  for (const char* s : {"100kPa", "400kPa"}) {
    for (const char* kind : {"sweep", "spectrum", "peaks", "mode-shapes"})
      expected.insert(std::string(kind) + "/main/s3/" + s + "/A=3e-06/mu=0.22");
    expected.insert(std::string("modes/main/s3/") + s + "/mu=0.22");
    expected.insert(std::string("layer/main/s3/") + s + "/mu=0.22");
    expected.insert(std::string("resonance-modulus/main/s3/") + s + "/mu=0.22");
  }
  expected.insert("collapse/s3/mu=0.22");
  EXPECT_EQ(changed(before, after), expected);
}

TEST(CampaignKeys, CheckpointCadenceAndNamesDoNotChangeKeys) {
  json doc = test::tiny_workflow();
  const auto before = keys_by_label(doc);
  doc["preparation"]["checkpoint"]["simulated_time"] = 1e-3;
  doc["sweeps"][0]["checkpoint_every"] = 3;
  EXPECT_TRUE(changed(before, keys_by_label(doc)).empty());
}

TEST(CampaignKeys, FrictionVariantsShareThePreparation) {
  json doc = test::tiny_workflow();
  doc["sweeps"][0]["friction"] = {0.22, 50};
  const Campaign c = expand(parse_workflow(doc));
  int sweeps = 0;
  for (const NodeSpec& n : c.nodes) sweeps += n.kind == StageKind::sweep;
  EXPECT_EQ(sweeps, 8);
  const std::size_t a = c.find("sweep/main/s3/100kPa/A=2e-07/mu=0.22");
  const std::size_t b = c.find("sweep/main/s3/100kPa/A=2e-07/mu=50");
  ASSERT_NE(a, Campaign::npos);
  ASSERT_NE(b, Campaign::npos);
  EXPECT_EQ(c.nodes[a].inputs, c.nodes[b].inputs);
  EXPECT_NE(c.nodes[a].key, c.nodes[b].key);
}

TEST(CampaignKeys, ASweepGroupsSeedsChooseThePackingsItDrives) {
  json doc = test::tiny_workflow();
  doc["samples"]["seeds"] = {3, 4};
  const auto both = keys_by_label(doc);
  doc["sweeps"][0]["seeds"] = {3};
  const auto one = keys_by_label(doc);
  int sweeps = 0, preparations = 0;
  for (const auto& [label, key] : one) {
    sweeps += label.rfind("sweep/", 0) == 0;
    preparations += label.rfind("preparation/", 0) == 0;
    EXPECT_EQ(label.find("/s4/") != std::string::npos && label.rfind("sweep/", 0) == 0, false);
    EXPECT_EQ(both.at(label), key) << label;  // the filter changes no key
  }
  EXPECT_EQ(sweeps, 4);
  EXPECT_EQ(preparations, 4);
  EXPECT_TRUE(one.count("moduli-vs-stress/s4"));

  doc["sweeps"][0]["seeds"] = {5};
  try {
    parse_workflow(doc);
    FAIL() << "a seed outside samples.seeds was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("sweeps[0].seeds[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one of samples.seeds"), std::string::npos) << e.what();
  }
}

TEST(CampaignKeys, CostEstimateIsTheSumOfWholePeriods) {
  const Campaign c = expand(parse_workflow(test::tiny_workflow()));
  const NodeSpec& s = c.nodes[c.find("sweep/main/s3/100kPa/A=2e-07/mu=0.22")];
  // Six frequencies 1.2e5 .. 4.2e5 rad/s, 10 periods each at dt = 8e-8 s.
  std::int64_t expected = 0;
  for (int k = 0; k < 6; ++k) {
    const double omega = 1.2e5 + k * 0.6e5;
    expected += std::llround(10 * 2 * 3.141592653589793 / omega / 8e-8);
  }
  EXPECT_EQ(s.estimated_steps, expected);
  const NodeSpec& p = c.nodes[c.find("preparation/s3/100kPa")];
  EXPECT_EQ(p.estimated_steps,
            std::llround(3e-3 / 8e-8) + std::llround(1e-3 / 8e-8) + std::llround(2e-3 / 8e-8));
}

}  // namespace
}  // namespace gs::pipeline
