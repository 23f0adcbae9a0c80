// The Slurm coordinator (`run --executor slurm`) against a stand-in Slurm (fake_slurm/: sbatch
// starts the job script at once as a local process, squeue lists them), so that its logic is
// tested on every machine; tests/cluster runs it against a real Slurm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "pipeline/exec/slurm_client.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class SlurmCoordinator : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    nlohmann::json doc = test::one_stress_workflow(4);
    // A second sweep group on its own: it does not depend on the first one's sweeps.
    doc["sweeps"].push_back(doc["sweeps"][0]);
    doc["sweeps"][1]["name"] = "other";
    doc["sweeps"][1]["amplitudes"] = {5e-7};
    workflow_ = test::write_json(dir_ + "/tiny.json", doc);
    campaign_ = expand(parse_workflow(doc));
    saved_path_ = std::getenv("PATH");
    ::setenv(
        "PATH",
        (std::string(GS_SOURCE_DIR) + "/tests/unit/pipeline/fake_slurm:" + saved_path_).c_str(), 1);
    ::setenv("FAKE_SLURM_DIR", (dir_ + "/slurm-state").c_str(), 1);
    ::unsetenv("FAKE_SLURM_FAIL");
  }
  void TearDown() override {
    // No job outlives its test.
    test::run_program(std::string(GS_SOURCE_DIR) + "/tests/unit/pipeline/fake_slurm/scancel",
                      job_ids(), dir_ + "/teardown.txt");
    ::setenv("PATH", saved_path_.c_str(), 1);
    ::unsetenv("FAKE_SLURM_DIR");
    ::unsetenv("FAKE_SLURM_FAIL");
  }
  std::vector<std::string> job_ids() const {
    std::vector<std::string> ids;
    std::error_code ec;
    for (auto it = fs::directory_iterator(dir_ + "/slurm-state", ec); !ec && it != fs::end(it);
         it.increment(ec))
      if (it->path().extension() == ".job") ids.push_back(it->path().stem().string());
    return ids;
  }
  std::vector<std::string> coordinator(const std::string& cache) const {
    return {"run", workflow_, "--cache", cache, "--executor", "slurm", "--poll-interval", "0.2"};
  }
  std::string label(StageKind kind, const std::string& group = "main") const {
    for (const NodeSpec& n : campaign_.nodes)
      if (n.kind == kind && (n.at.sweep.empty() || n.at.sweep == group)) return n.label;
    return "";
  }
  std::string dir_, workflow_, saved_path_;
  Campaign campaign_;
};

TEST_F(SlurmCoordinator, RunsTheCampaignAsJobsWithTheLocalResults) {
  const std::string cache = dir_ + "/cache", log = dir_ + "/coordinator.txt";
  ASSERT_EQ(test::run_grainsweep(coordinator(cache), log), 0) << test::read_file(log);
  const std::string out = test::read_file(log);
  int dem = 0, cheap = 0;
  for (const NodeSpec& n : campaign_.nodes) (n.estimated_steps > 0 ? dem : cheap)++;
  // One job per DEM node; packing and analysis ran in the coordinator.
  EXPECT_EQ(count_of(out, "[submit]"), dem) << out;
  EXPECT_EQ(int(job_ids().size()), dem);
  EXPECT_NE(out.find("[submit] " + label(StageKind::preparation) + ": job 100"), std::string::npos)
      << out;
  EXPECT_NE(out.find(msg("nodes run: ", campaign_.nodes.size(),
                         ", reused from cache: 0, total: ", campaign_.nodes.size())),
            std::string::npos)
      << out;
  EXPECT_NE(out.find(label(StageKind::sweep) + "  job 10"), std::string::npos) << out;
  // Byte-identical to a local run.
  const std::string reference = dir_ + "/reference", plain = dir_ + "/plain.txt";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", reference, "-q"}, plain), 0);
  const std::string a = dir_ + "/export-local", b = dir_ + "/export-slurm";
  ASSERT_EQ(test::run_grainsweep({"export", workflow_, "--cache", reference, "--to", a}, plain), 0);
  ASSERT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", b}, plain), 0);
  test::expect_same_exports(a, b);
  // Run again: everything is cached, nothing is submitted.
  const std::string again = dir_ + "/again.txt";
  ASSERT_EQ(test::run_grainsweep(coordinator(cache), again), 0) << test::read_file(again);
  EXPECT_EQ(count_of(test::read_file(again), "[submit]"), 0);
  EXPECT_NE(
      test::read_file(again).find(msg("nodes run: 0, reused from cache: ", campaign_.nodes.size())),
      std::string::npos);
}

TEST_F(SlurmCoordinator, ANodeFailingTwiceIsReportedAndTheOthersGoOn) {
  const std::string sweep = label(StageKind::sweep, "main");
  const NodeSpec& failing = campaign_.nodes[campaign_.find(sweep)];
  ::setenv("FAKE_SLURM_FAIL", ("gs-" + failing.key.substr(0, 16)).c_str(), 1);
  const std::string cache = dir_ + "/cache", log = dir_ + "/coordinator.txt";
  EXPECT_EQ(test::run_grainsweep(coordinator(cache), log), 1) << test::read_file(log);
  const std::string out = test::read_file(log);
  // Submitted, failed, resubmitted once, failed again, reported with its stderr tail.
  EXPECT_EQ(count_of(out, "[FAILED] " + sweep + ": job"), 2) << out;
  EXPECT_EQ(count_of(out, "[resub ] " + sweep), 1) << out;
  EXPECT_NE(out.find("a failure staged by the test"), std::string::npos) << out;
  EXPECT_NE(out.find("failure 2 of 2"), std::string::npos) << out;
  // Its dependants are skipped; the other group's sweep and analysis completed.
  EXPECT_NE(out.find("[skip  ] " + label(StageKind::spectrum, "main")), std::string::npos) << out;
  EXPECT_NE(out.find("[done  ] " + label(StageKind::sweep, "other")), std::string::npos) << out;
  EXPECT_NE(out.find("[done  ] " + label(StageKind::peaks, "other")), std::string::npos) << out;
  EXPECT_NE(out.find("failed twice"), std::string::npos) << out;
}

TEST_F(SlurmCoordinator, ARestartedCoordinatorLeavesRunningJobsAlone) {
  const std::string cache = dir_ + "/cache", first = dir_ + "/first.txt";
  const pid_t pid = test::spawn_grainsweep(coordinator(cache), first);
  ASSERT_GT(pid, 0);
  const std::string sweep = label(StageKind::sweep, "main");
  ASSERT_TRUE(test::wait_until(pid, [&] {
    return test::read_file(first).find("[submit] " + sweep) != std::string::npos;
  })) << test::read_file(first);
  ::kill(pid, SIGKILL);  // the coordinator dies; its jobs go on
  test::wait_child(pid);
  const std::vector<std::string> before = job_ids();
  const std::string second = dir_ + "/second.txt";
  ASSERT_EQ(test::run_grainsweep(coordinator(cache), second), 0) << test::read_file(second);
  const std::string out = test::read_file(second);
  // The jobs still running were adopted (or had finished); none was submitted a second time.
  const NodeSpec& node = campaign_.nodes[campaign_.find(sweep)];
  int jobs_of_sweep = 0;
  for (const std::string& id : job_ids())
    jobs_of_sweep += test::read_file(dir_ + "/slurm-state/" + id + ".job")
                         .find("gs-" + node.key.substr(0, 16)) != std::string::npos;
  EXPECT_EQ(jobs_of_sweep, 1) << out;
  EXPECT_EQ(count_of(out, "[submit] " + sweep), 0) << out;
  EXPECT_GE(job_ids().size(), before.size());
  EXPECT_NE(out.find(msg("total: ", campaign_.nodes.size())), std::string::npos) << out;
}

TEST_F(SlurmCoordinator, ACancelledJobIsResubmittedAndResumes) {
  nlohmann::json doc = test::one_stress_workflow(12);
  doc["sweeps"][0]["amplitudes"] = {2e-7};
  doc["sweeps"][0]["periods"] = 40;
  workflow_ = test::write_json(dir_ + "/long.json", doc);
  campaign_ = expand(parse_workflow(doc));
  const std::string cache = dir_ + "/cache", log = dir_ + "/coordinator.txt";
  const pid_t pid = test::spawn_grainsweep(coordinator(cache), log);
  const NodeSpec& sweep = campaign_.nodes[campaign_.find(label(StageKind::sweep))];
  const std::string progress = cache + "/partial/" + sweep.key + "/progress.json";
  ASSERT_TRUE(test::wait_until(pid, [&] { return fs::exists(progress); })) << test::read_file(log);
  std::string job;
  for (const std::string& id : job_ids())
    if (test::read_file(dir_ + "/slurm-state/" + id + ".job").find(sweep.key.substr(0, 16)) !=
        std::string::npos)
      job = id;
  ASSERT_FALSE(job.empty());
  test::run_program(std::string(GS_SOURCE_DIR) + "/tests/unit/pipeline/fake_slurm/scancel", {job},
                    dir_ + "/scancel.txt");
  EXPECT_EQ(test::wait_child(pid), 0) << test::read_file(log);
  const std::string out = test::read_file(log);
  EXPECT_NE(out.find("[stopped] " + sweep.label + ": job " + job + " stopped (CANCELLED)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("[resub ] " + sweep.label), std::string::npos) << out;
  EXPECT_NE(out.find("[done  ] " + sweep.label), std::string::npos) << out;
  EXPECT_NE(out.find("(resumed)"), std::string::npos) << out;
}

TEST_F(SlurmCoordinator, MaxJobsBoundsTheJobsAtOnce) {
  const std::string cache = dir_ + "/cache", log = dir_ + "/coordinator.txt";
  std::vector<std::string> args = coordinator(cache);
  args.insert(args.end(), {"--max-jobs", "1"});
  ASSERT_EQ(test::run_grainsweep(args, log), 0) << test::read_file(log);
  // The job records' run times never overlap: one job at a time.
  std::vector<std::pair<double, double>> runs;
  for (const auto& e : fs::directory_iterator(cache + "/slurm/exits"))
    if (e.path().filename().string().find(".r0.json") != std::string::npos) {
      const auto j = nlohmann::json::parse(test::read_file(e.path().string()));
      runs.emplace_back(j.at("start").get<double>(), j.at("end").get<double>());
    }
  std::sort(runs.begin(), runs.end());
  ASSERT_EQ(runs.size(), 4u);  // preparation and three sweeps
  for (std::size_t k = 1; k < runs.size(); ++k)
    EXPECT_GE(runs[k].first, runs[k - 1].second) << "jobs " << k - 1 << " and " << k << " overlap";
  EXPECT_NE(test::read_file(log).find("at most 1 at once"), std::string::npos);
}

TEST(SlurmTime, ParsesSlurmsFormatsAndRefusesOthers) {
  EXPECT_EQ(parse_slurm_time("90"), 5400);
  EXPECT_EQ(parse_slurm_time("1:30"), 90);
  EXPECT_EQ(parse_slurm_time("2:00:00"), 7200);
  EXPECT_EQ(parse_slurm_time("1-12"), 129600);
  EXPECT_EQ(parse_slurm_time("1-12:30"), 131400);
  EXPECT_EQ(parse_slurm_time("1-0:0:10"), 86410);
  EXPECT_EQ(parse_slurm_time("UNLIMITED"), 0);
  for (const char* bad : {"", "abc", "1:2:3:4", "0:30", "-5", "1:", "1--2"})
    EXPECT_THROW(parse_slurm_time(bad), InputError) << bad;
  // Half of a short limit, a tenth of a longer one between one and five minutes.
  EXPECT_EQ(warning_margin(60), 30);
  EXPECT_EQ(warning_margin(120), 60);
  EXPECT_EQ(warning_margin(1200), 120);
  EXPECT_EQ(warning_margin(86400), 300);
}

}  // namespace
}  // namespace gs::pipeline
