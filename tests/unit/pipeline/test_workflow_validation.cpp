// Validation of workflow files: defaults are the paper's values, and every refusal names the
// JSON path, the value found and what was expected.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "pipeline/workflow/parse_workflow.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

/// The message of the InputError parse_workflow throws for `doc` (fails the test if none).
std::string refusal(const json& doc) {
  try {
    parse_workflow(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << doc.dump();
  return "";
}

void expect_mentions(const std::string& text, std::initializer_list<const char*> parts) {
  for (const char* p : parts)
    EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' not in: " << text;
}

TEST(WorkflowValidation, EmptyDocumentGivesThePapersValues) {
  const Workflow w = parse_workflow(json::object(), "paper");
  EXPECT_EQ(w.name, "paper");
  const auto& p = w.samples.packing;
  EXPECT_EQ(p.count, 4100);
  EXPECT_EQ(p.radius_small, 3e-4);
  EXPECT_EQ(p.radius_large, 4e-4);
  EXPECT_EQ(p.mass_fraction_small, 0.6);
  EXPECT_EQ(p.lx, 1e-2);
  EXPECT_EQ(p.height, 2.5e-2);
  EXPECT_EQ(p.material.youngs_modulus, 65e9);
  EXPECT_EQ(p.material.friction, 0.22);
  EXPECT_EQ(p.settings.dt, 8e-8);
  // Ten log-spaced stresses from 10 to 1438 kPa: sigma_k = 1e4 * 143.8^(k/9).
  ASSERT_EQ(w.samples.stresses.size(), 10u);
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(w.samples.stresses[k], 1e4 * std::pow(143.8, k / 9.0),
                1e-9 * w.samples.stresses[k]);
  EXPECT_EQ(w.samples.stresses.front(), 1e4);
  EXPECT_EQ(w.samples.stresses.back(), 1.438e6);
  EXPECT_EQ(w.preparation.compaction.duration, 0.2);
  EXPECT_EQ(w.preparation.perturbation.duration, 2.0);
  EXPECT_EQ(w.preparation.perturbation.omega, 1.26e5);
  EXPECT_EQ(w.preparation.relaxation.duration, 7.8);
  EXPECT_EQ(w.analysis.peaks.omega_max, 2.5e5);
  EXPECT_TRUE(w.sweeps.empty());
}

TEST(WorkflowValidation, SweepDefaultsAreThePapersProtocol) {
  const Workflow w = parse_workflow(json::parse(R"({"sweeps": [{"amplitudes": [5e-8, 6e-5]}]})"));
  ASSERT_EQ(w.sweeps.size(), 1u);
  const SweepSpec& s = w.sweeps[0];
  EXPECT_EQ(s.step.periods, 100);
  EXPECT_EQ(s.step.averaging_periods, 60);
  EXPECT_EQ(s.step.samples_per_period, 50);
  // 6.2e3 to 6.2e5 rad/s by 1.9e2: floor((6.2e5 - 6.2e3) / 190) + 1 = 3231 frequencies.
  ASSERT_EQ(s.omegas.size(), 3231u);
  EXPECT_EQ(s.omegas.front(), 6.2e3);
  EXPECT_NEAR(s.omegas.back(), 6.2e3 + 3230 * 190.0, 1e-6);
  EXPECT_EQ(s.stresses, w.samples.stresses);
  EXPECT_EQ(s.friction, std::vector<Real>{0.22});
}

TEST(WorkflowValidation, UnknownKeysAreErrors) {
  expect_mentions(refusal(json::parse(R"({"samples": {"cuont": 100}})")),
                  {"samples.cuont", "unknown field", "100"});
  expect_mentions(refusal(json::parse(R"({"sweeps": [{"amplitudes": [1e-7], "peroids": 3}]})")),
                  {"sweeps[0].peroids", "unknown field"});
  expect_mentions(refusal(json::parse(R"({"colour": "blue"})")), {"colour", "unknown field"});
}

TEST(WorkflowValidation, NegativeRadiusIsRefusedWithTheReason) {
  expect_mentions(refusal(json::parse(R"({"samples": {"radius_small": -3e-4}})")),
                  {"samples.radius_small", "-0.0003", "positive", "length"});
}

TEST(WorkflowValidation, AveragingLongerThanTheDriveIsRefused) {
  expect_mentions(
      refusal(json::parse(
          R"({"sweeps": [{"amplitudes": [1e-7], "periods": 50, "averaging_periods": 60}]})")),
      {"sweeps[0].averaging_periods", "60", "N' <= N = 50"});
}

TEST(WorkflowValidation, NonPositiveStressIsRefused) {
  expect_mentions(refusal(json::parse(R"({"samples": {"stresses": [1e5, 0]}})")),
                  {"samples.stresses[1]", "0", "sigma > 0"});
  expect_mentions(refusal(json::parse(R"({"samples": {"stresses": [-1e5]}})")),
                  {"samples.stresses[0]", "-100000", "compressive"});
}

TEST(WorkflowValidation, TypesRangesAndNamesAreChecked) {
  expect_mentions(refusal(json::parse(R"({"samples": {"count": "many"}})")),
                  {"samples.count", "\"many\"", "an integer"});
  expect_mentions(refusal(json::parse(R"({"analysis": {"local_strain": {"edge": "mirror"}}})")),
                  {"analysis.local_strain.edge", "mirror", "\"trim\"", "\"linear_extrapolate\""});
  expect_mentions(refusal(json::parse(R"({"material": {"poisson_ratio": 0.5}})")),
                  {"material.poisson_ratio", "0.5", "(-1, 0.5)"});
  expect_mentions(refusal(json::parse(R"({"sweeps": [{"amplitudes": [1e-6, 1e-7]}]})")),
                  {"sweeps[0].amplitudes[1]", "increasing"});
  expect_mentions(refusal(json::parse(R"({"samples": {"stresses": [1e5]},
                              "sweeps": [{"amplitudes": [1e-7], "stresses": [2e5]}]})")),
                  {"sweeps[0].stresses[0]", "200000", "samples.stresses"});
  expect_mentions(refusal(json::parse(R"({"sweeps": [{"amplitudes": [1e-7]}, {"amplitudes": [1e-7],
                                           "name": "sweep0"}]})")),
                  {"sweeps[1].name", "sweep0"});
  expect_mentions(refusal(json::parse(R"({"samples": {"box": {"lx": 1e-3}}})")),
                  {"box", "minimum image"});
  expect_mentions(
      refusal(json::parse(R"({"sweeps": [{"amplitudes": [1e-7], "samples_per_period": 2}]})")),
      {"sweeps[0].samples_per_period", "2"});
}

TEST(WorkflowValidation, TimeStepFarAboveTheRuleIsRefusedAndAboveItWarned) {
  // docs/stability.md: dt_c = 2.0e-7 s for the paper's glass and smallest radius 0.3 mm.
  expect_mentions(refusal(json::parse(R"({"integration": {"dt": 1e-6}})")),
                  {"integration.dt", "1e-06 s", "at most", "docs/stability.md"});
  const Workflow warned = parse_workflow(json::parse(R"({"integration": {"dt": 1.5e-7}})"));
  EXPECT_NE(time_step_warning(warned).find("above the safe time step"), std::string::npos);
  EXPECT_EQ(time_step_warning(parse_workflow(json::object())), "");
}

TEST(WorkflowValidation, ShippedWorkflowsAreValid) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::string(GS_SOURCE_DIR) + "/workflows")) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_workflow(entry.path().string())) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 9);  // demo, paper, paper-fast, paper-reduced, accuracy*, front/*, ...
  EXPECT_NO_THROW(parse_workflow(test::tiny_workflow()));
}

TEST(WorkflowValidation, PaperWorkflowRunsThePapersFixedStages) {
  // The paper runs fixed stages of 0.2, 2 and 7.8 s: no equilibrium criterion may end one early.
  const Workflow w = load_workflow(std::string(GS_SOURCE_DIR) + "/workflows/paper.json");
  const PreparationSpec& p = w.preparation;
  EXPECT_EQ(p.compaction.duration, 0.2);
  EXPECT_EQ(p.perturbation.duration, 2.0);
  EXPECT_EQ(p.relaxation.duration, 7.8);
  EXPECT_FALSE(p.compaction.criterion.enabled);
  EXPECT_FALSE(p.perturbation.criterion.enabled);
  EXPECT_FALSE(p.relaxation.criterion.enabled);
  // docs/workflow-format.md: the perturbation's criterion is off unless a workflow turns it on.
  EXPECT_FALSE(parse_workflow(json::object()).preparation.perturbation.criterion.enabled);
}

}  // namespace
}  // namespace gs::pipeline
