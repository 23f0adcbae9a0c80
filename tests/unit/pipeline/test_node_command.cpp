// `grainsweep node` computes exactly one node with clear exit codes and resumes from its
// checkpoint bitwise; `export` only reads (a corrupt entry stays for run to replace, a read-only
// cache exports).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

class NodeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    nlohmann::json doc = test::one_stress_workflow(8);
    doc["sweeps"][0]["amplitudes"] = {2e-7};
    doc["sweeps"][0]["periods"] = 30;
    workflow_ = test::write_json(dir_ + "/tiny.json", doc);
    campaign_ = expand(parse_workflow(doc));
    log_ = dir_ + "/log.txt";
  }
  std::string label(StageKind kind) const {
    for (const NodeSpec& n : campaign_.nodes)
      if (n.kind == kind) return n.label;
    return "";
  }
  int node(const std::string& name, const std::string& cache, const std::string& log) {
    return test::run_grainsweep({"node", workflow_, name, "--cache", cache}, log);
  }
  std::string dir_, workflow_, log_;
  Campaign campaign_;
};

TEST_F(NodeCommand, ComputesOneNodeWithClearExitCodesAndResumesBitwise) {
  const std::string cache = dir_ + "/cache", sweep = label(StageKind::sweep);
  // An input is missing: 4, and nothing is computed.
  EXPECT_EQ(node(sweep, cache, log_), 4);
  EXPECT_NE(test::read_file(log_).find("is not in the cache"), std::string::npos);
  EXPECT_EQ(node("packing/s3", cache, log_), 0);
  // By key prefix; a second call finds it cached.
  const std::string prep_key = campaign_.nodes[campaign_.find(label(StageKind::preparation))].key;
  EXPECT_EQ(node(prep_key.substr(0, 10), cache, log_), 0);
  const std::string again = dir_ + "/again.txt";
  EXPECT_EQ(node(prep_key, cache, again), 0);
  EXPECT_NE(test::read_file(again).find("[cached]"), std::string::npos) << test::read_file(again);
  EXPECT_EQ(node("no/such/node", cache, log_), 2);

  // SIGUSR1 (Slurm's time-limit warning) mid-sweep: 130 and a checkpoint; then it resumes.
  const std::string sweep_key = campaign_.nodes[campaign_.find(sweep)].key;
  const std::string progress = cache + "/partial/" + sweep_key + "/progress.json";
  const pid_t pid =
      test::spawn_grainsweep({"node", workflow_, sweep, "--cache", cache}, dir_ + "/stop.txt");
  ASSERT_TRUE(test::wait_until(pid, [&] { return fs::exists(progress); }))
      << test::read_file(dir_ + "/stop.txt");
  // A second process finds the node busy: 75.
  EXPECT_EQ(node(sweep, cache, dir_ + "/busy.txt"), 75);
  EXPECT_NE(test::read_file(dir_ + "/busy.txt").find("is being computed by grainsweep node"),
            std::string::npos)
      << test::read_file(dir_ + "/busy.txt");
  ::kill(pid, SIGUSR1);
  EXPECT_EQ(test::wait_child(pid), 130) << test::read_file(dir_ + "/stop.txt");
  EXPECT_TRUE(fs::exists(progress));
  const std::string resumed = dir_ + "/resumed.txt";
  EXPECT_EQ(node(sweep, cache, resumed), 0);
  EXPECT_NE(test::read_file(resumed).find("(resumed)"), std::string::npos)
      << test::read_file(resumed);
  for (const NodeSpec& n : campaign_.nodes) EXPECT_EQ(node(n.label, cache, log_), 0) << n.label;

  // The same bytes as one uninterrupted run.
  const std::string reference = dir_ + "/reference";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", reference, "-q"}, log_), 0);
  const std::string a = dir_ + "/export-a", b = dir_ + "/export-b";
  ASSERT_EQ(test::run_grainsweep({"export", workflow_, "--cache", reference, "--to", a}, log_), 0);
  ASSERT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", b}, log_), 0);
  test::expect_same_exports(a, b);
}

TEST_F(NodeCommand, ExportKeepsACorruptEntryAndReadsAReadOnlyCache) {
  const std::string cache = dir_ + "/cache";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", cache, "-q"}, log_), 0);
  const NodeSpec& peaks = campaign_.nodes[campaign_.find(label(StageKind::peaks))];
  const std::string entry =
      cache + "/entries/" + peaks.key.substr(0, 2) + "/" + peaks.key + "/data.h5";
  {
    std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x5a');
  }
  const std::string export_log = dir_ + "/export.txt";
  EXPECT_EQ(test::run_grainsweep({"export", workflow_, "--cache", cache, "--to", dir_ + "/e1"},
                                 export_log),
            4);
  EXPECT_NE(test::read_file(export_log).find("is corrupt"), std::string::npos)
      << test::read_file(export_log);
  EXPECT_TRUE(fs::exists(entry)) << "export (a reader) removed an entry";
  // run replaces it (under the entry's lock).
  EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", cache, "-q"}, log_), 0);

  // Read-only: no write permission anywhere in the cache, and no lock file.
  fs::remove(cache + "/lock");
  const std::string target = dir_ + "/e2";
  fs::create_directories(target);
  std::vector<std::string> args = {"export", workflow_, "--cache", cache, "--to", target};
  if (::geteuid() == 0) {
    // root writes through permission bits: export as an unprivileged user instead.
    if (!fs::exists("/usr/bin/setpriv"))
      GTEST_SKIP() << "running as root without setpriv: cannot make the cache read-only";
    fs::permissions(target, fs::perms::all);
    args.insert(args.begin(), {"--reuid=65534", "--regid=65534", "--clear-groups", "--",
                               std::string(GS_GRAINSWEEP_BIN)});
  }
  for (const auto& e : fs::recursive_directory_iterator(cache))
    fs::permissions(e.path(),
                    fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                    fs::perm_options::remove);
  fs::permissions(cache, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  const std::string ro_log = dir_ + "/read-only.txt";
  const int rc = ::geteuid() == 0 ? test::run_program("/usr/bin/setpriv", args, ro_log)
                                  : test::run_grainsweep(args, ro_log);
  fs::permissions(cache, fs::perms::owner_write, fs::perm_options::add);
  for (const auto& e : fs::recursive_directory_iterator(cache))
    fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  EXPECT_EQ(rc, 0) << test::read_file(ro_log);
  EXPECT_TRUE(fs::exists(target + "/summary.json")) << test::read_file(ro_log);
}

}  // namespace
}  // namespace gs::pipeline
