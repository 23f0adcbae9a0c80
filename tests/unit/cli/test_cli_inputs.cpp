// The front door of the grainsweep binary: every option and scene field outside its stated
// range is refused before anything runs, as an input error (exit status 2) whose message names
// the option or JSON path, the value and the range; blow-ups stop as numerical errors (status
// 3); nothing hangs (each command runs under a time limit and a hang fails the test).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../pipeline/run_helpers.hpp"
#include "io/hdf5/checkpoint.hpp"

namespace gs::cli {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;  ///< exit status, 128 + signal when killed by one
  bool timed_out = false;
  double seconds = 0;
  std::string output;  ///< stdout and stderr
};

/// Runs the binary with `args`, killing it (and reporting a time-out) after `limit_s`.
Outcome run_cli(const std::vector<std::string>& args, const std::string& dir, double limit_s = 20) {
  const std::string log = dir + "/cli-log.txt";
  fs::remove(log);
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const pid_t pid = pipeline::test::spawn_grainsweep(args, log);
  if (pid <= 0) return out;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (elapsed() > limit_s) {
      out.timed_out = true;
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  out.seconds = elapsed();
  out.output = pipeline::test::read_file(log);
  return out;
}

class CliInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::string(GS_BINARY_DIR) + "/test-output/cli/" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/a-directory");
  }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
    return dir_ + "/" + name;
  }
  /// A prepared-sample checkpoint (two beads at rest) for the protocol commands.
  std::string sample() {
    dem::DemState s;
    s.box = dem::PeriodicBox(2e-3, 2e-3);
    s.walls[1].y = 2e-3;
    s.particles.add(0, 3e-4, s.material.density, Vec3(0.5e-3, 1e-3, 1e-3));
    s.particles.add(1, 3e-4, s.material.density, Vec3(1.5e-3, 1e-3, 1e-3));
    io::write_checkpoint(dir_ + "/sample.h5", s, nlohmann::json::object());
    return dir_ + "/sample.h5";
  }
  /// A scene of two beads between fixed walls, with `beads` as its particle list.
  std::string scene(const std::string& name, const std::string& beads,
                    const std::string& extra = "") {
    return file(name, R"({"box": {"lx": 2e-3, "lz": 2e-3},
      "walls": {"bottom": {"y": 0}, "top": {"y": 2e-3}}, "particles": )" +
                          beads + R"(, "steps": 200)" + extra + "}");
  }
  /// Expects an input error (status 2) that names every part in `parts`, reached at once.
  void expect_refused(const std::vector<std::string>& args,
                      std::initializer_list<std::string> parts) {
    const Outcome o = run_cli(args, dir_);
    std::string command;
    for (const auto& a : args) command += " " + a;
    EXPECT_FALSE(o.timed_out) << command << ": still running after " << o.seconds << " s";
    EXPECT_EQ(o.status, 2) << command << ":\n" << o.output;
    EXPECT_NE(o.output.find("input error"), std::string::npos) << command << ":\n" << o.output;
    for (const std::string& p : parts)
      EXPECT_NE(o.output.find(p), std::string::npos) << command << ": '" << p << "' is not in:\n"
                                                     << o.output;
    EXPECT_LT(o.seconds, 10) << command << ": refused only after the work";
  }
  std::string dir_;
};

const char* kTwoBeads = R"([{"id": 0, "radius": 3e-4, "position": [0.5e-3, 1e-3, 1e-3]},
                            {"id": 1, "radius": 3e-4, "position": [1.5e-3, 1e-3, 1e-3]}])";

TEST_F(CliInputs, ThreadCountsOutsideOneToFourPerHardwareThreadAreRefused) {
  for (const char* n : {"0", "-1", "100000"}) {
    expect_refused({"run", "--threads", n}, {"--threads", n, "thread count in [1, "});
    expect_refused({"scene", "-j", n}, {"--threads", n, "thread count"});
    expect_refused({"protocol", "prepare", "--threads", n}, {"--threads", n, "thread count"});
  }
  expect_refused({"run", "--stepper-threads", "0"}, {"--stepper-threads", "0"});
  expect_refused({"scene", scene("threads.json", kTwoBeads, R"(, "threads": 100000)")},
                 {"threads", "100000", "expected an integer in [1, "});
}

TEST_F(CliInputs, NumbersOutsideTheirRangeAreRefusedBeforeAnythingRuns) {
  expect_refused({"protocol", "prepare", "--stress", "nan"}, {"--stress", "nan", "(0, "});
  expect_refused({"protocol", "prepare", "--stress", "inf"}, {"--stress", "inf"});
  expect_refused({"protocol", "prepare", "--stress", "-1"}, {"--stress", "-1", "Pa"});
  expect_refused({"protocol", "prepare", "--perturbation-time", "-1"},
                 {"--perturbation-time", "-1", "[0, "});
  expect_refused({"protocol", "prepare", "--seed", "-1"}, {"--seed", "-1", "integer in [0, "});
  expect_refused({"protocol", "prepare", "--beads", "0"}, {"--beads", "0"});
  expect_refused({"run", "--progress-interval", "-1"}, {"--progress-interval", "-1"});
  expect_refused({"status", "--rate", "0"}, {"--rate", "0"});
  const std::string s = sample();
  expect_refused({"protocol", "cycles", s, "--transit-times", "-1"}, {"--transit-times", "-1"});
  expect_refused({"protocol", "sweep", s, "--amplitude", "-1"}, {"--amplitude", "-1", "m"});
  expect_refused({"protocol", "sweep", s, "--count", "0"}, {"--count", "0"});
  expect_refused({"protocol", "sweep", s, "--friction", "-0.5"}, {"--friction", "-0.5"});
  expect_refused({"protocol", "sweep", s, "--stress", "-1"}, {"--stress", "-1"});
  expect_refused({"protocol", "sweep", s, "--from", "3e5", "--to", "1e5"},
                 {"--to", "above --from"});
  expect_refused({"protocol", "sweep", s, "--periods", "10", "--averaging", "20"},
                 {"--averaging", "at most --periods"});
}

TEST_F(CliInputs, OutputPathsAreCheckedBeforeTheWork) {
  expect_refused({"protocol", "prepare", "-o", "nodir/x.h5"}, {"--out", "nodir", "does not exist"});
  expect_refused({"protocol", "prepare", "-o", dir_ + "/a-directory"},
                 {"--out", "a-directory is a directory"});
  file("a-file", "x");
  expect_refused({"export", "--to", dir_ + "/a-file"}, {"--to", "a-file is a file"});
  expect_refused({"scene", scene("out.json", kTwoBeads,
                                 R"(, "output": {"directory": ")" + dir_ + "/a-file/out\"}")},
                 {"output.directory"});
}

TEST_F(CliInputs, ADirectoryGivenForAFileIsNamed) {
  const std::string d = dir_ + "/a-directory";
  expect_refused({"scene", d}, {d + " is a directory"});
  expect_refused({"validate", d}, {d + " is a directory"});
  expect_refused({"run", d}, {d + " is a directory"});
  expect_refused({"protocol", "sweep", d}, {d + " is a directory"});
}

TEST_F(CliInputs, SceneFieldsAreChecked) {
  expect_refused({"scene", scene("duplicate.json",
                                 R"([{"id": 4, "radius": 3e-4, "position": [0.5e-3, 1e-3, 1e-3]},
                                     {"id": 4, "radius": 3e-4, "position": [1.5e-3, 1e-3, 1e-3]}])")},
                 {"particles[1].id", "4", "particles[0] has it"});
  expect_refused({"scene", file("generator.json", R"({"box": {"lx": 2e-3, "lz": 2e-3},
      "walls": {"bottom": {"y": 0}, "top": {"y": 2e-3}},
      "generator": {"type": "random", "count": 3, "y_high": 3e-3}, "steps": 10})")},
                 {"generator.y_high", "between the walls"});
  expect_refused({"scene", scene("limit.json", kTwoBeads, R"(, "overlap_limit": 2)")},
                 {"overlap_limit", "(0, 1]"});
  // The time-step rule (docs/stability.md): refused far above it, warned above it.
  expect_refused({"scene", scene("dt.json", kTwoBeads, R"(, "dt": 1e-6)")},
                 {"dt", "1e-06 s", "at most"});
  const Outcome warned =
      run_cli({"scene", scene("dt-warn.json", kTwoBeads, R"(, "dt": 1.5e-7)")}, dir_);
  EXPECT_EQ(warned.status, 0) << warned.output;
  EXPECT_NE(warned.output.find("warning: dt = "), std::string::npos) << warned.output;
}

TEST_F(CliInputs, BeadsTooFastToBeSteppedStopWithANumericalError) {
  // 1e150 m/s, and 1e6 m/s towards another bead (0.08 m a step: through it unseen); both ran
  // 200 steps without an error before the step length was checked.
  for (const char* speed : {"1e150", "1e6", "400"}) {
    const std::string beads =
        std::string(
            R"([{"id": 0, "radius": 3e-4, "position": [0.5e-3, 1e-3, 1e-3], "velocity": [)") +
        speed + R"(, 0, 0]}, {"id": 1, "radius": 3e-4, "position": [1.5e-3, 1e-3, 1e-3]}])";
    const Outcome o = run_cli({"scene", scene("fast.json", beads)}, dir_);
    EXPECT_FALSE(o.timed_out);
    EXPECT_EQ(o.status, 3) << speed << ":\n" << o.output;
    for (const char* part : {"step 1 ", "bead 0 (id 0)", "displacement in one step"})
      EXPECT_NE(o.output.find(part), std::string::npos) << speed << ":\n" << o.output;
  }
}

TEST_F(CliInputs, ASceneStoppedByAnErrorLeavesNoFileUnderItsFinalName) {
  // Two beads placed half a radius into each other stop at step 1 (overlap above the limit).
  const std::string beads = R"([{"id": 0, "radius": 3e-4, "position": [0.7e-3, 1e-3, 1e-3]},
                                {"id": 1, "radius": 3e-4, "position": [1.0e-3, 1e-3, 1e-3]}])";
  const std::string out = dir_ + "/out";
  const Outcome o = run_cli(
      {"scene", scene("overlap.json", beads, R"(, "output": {"directory": ")" + out + "\"}")},
      dir_);
  EXPECT_EQ(o.status, 3) << o.output;
  EXPECT_FALSE(fs::exists(out + "/particles.csv"));
  EXPECT_FALSE(fs::exists(out + "/walls.csv"));
  EXPECT_TRUE(fs::exists(out + "/particles.csv.partial"));  // kept for diagnosis
  // A complete run writes the final names (and drops the earlier run's partial files).
  const Outcome ok = run_cli(
      {"scene", scene("fine.json", kTwoBeads, R"(, "output": {"directory": ")" + out + "\"}")},
      dir_);
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_TRUE(fs::exists(out + "/particles.csv"));
  EXPECT_TRUE(fs::exists(out + "/walls.csv"));
  EXPECT_FALSE(fs::exists(out + "/particles.csv.partial"));
}

TEST_F(CliInputs, BenchCoresTimesACacheLineBetweenTwoCpus) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one CPU";
  const Outcome o = run_cli({"bench", "cores", "--round-trips", "200", "--repeats", "1",
                             "--handover", "4096", "--handovers", "20"},
                            dir_);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::size_t at = o.output.find("round_trip_ns=");
  ASSERT_NE(at, std::string::npos) << o.output;
  // A line crosses between two cores in tens to hundreds of ns; far more means a CPU was shared.
  const double ns = std::stod(o.output.substr(at + 14));
  EXPECT_GT(ns, 5.0) << o.output;
  EXPECT_LT(ns, 1e7) << o.output;
  for (const char* key : {"handover_read_us=", "handover_write_us=", "handover_stream_write_us="}) {
    const std::size_t k = o.output.find(key);
    ASSERT_NE(k, std::string::npos) << key << " is not in:\n" << o.output;
    EXPECT_GT(std::stod(o.output.substr(k + std::strlen(key))), 0.0) << o.output;
  }
  expect_refused({"bench", "cores", "--cpus", "0"}, {"--cpus", "at least two CPUs"});
  expect_refused({"bench", "cores", "--cpus", "0,1000"}, {"--cpus", "CPU 1000", "expected one of"});
}

TEST_F(CliInputs, BenchMemoryTimesStreamingAgainstTheFootprint) {
  const Outcome o = run_cli({"bench", "memory", "--sizes", "0.25,64", "--repeats", "1"}, dir_);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::size_t at = o.output.find("gb_per_s=");
  ASSERT_NE(at, std::string::npos) << o.output;
  const std::string rates = o.output.substr(at + 9);
  const double small = std::stod(rates), large = std::stod(rates.substr(rates.find(',') + 1));
  // Any core streams more than 0.1 GB/s; what fits its caches streams no slower than memory,
  // with room for a host that slows down between the two timings.
  EXPECT_GT(small, 0.1) << o.output;
  EXPECT_GT(large, 0.1) << o.output;
  EXPECT_LT(large, 1.5 * small) << o.output;
  EXPECT_NE(o.output.find("footprint_mb=0.25,64 "), std::string::npos) << o.output;
  expect_refused({"bench", "memory", "--sizes", "4,2"}, {"--sizes", "increasing order"});
}

TEST_F(CliInputs, BenchTileWritesCopiesInXAndZ) {
  const std::string scene = std::string(GS_SOURCE_DIR) + "/data/bench/packed_4100.json";
  const Outcome o = run_cli(
      {"bench", "tile", "3", "--copies-z", "2", "--scene", scene, "-o", dir_ + "/t.json"}, dir_);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("24600 beads in a 0.03 x 0.02 m cell"), std::string::npos) << o.output;
  expect_refused(
      {"bench", "tile", "2", "--copies-z", "0", "--scene", scene, "-o", dir_ + "/u.json"},
      {"--copies-z"});
}

TEST_F(CliInputs, BenchRunComparesTheHaloWithTheRunsReadingEachOther) {
  const std::string scene = std::string(GS_SOURCE_DIR) + "/data/bench/packed_4100.json";
  const Outcome o = run_cli({"bench", "run", "--scene", scene, "--steps", "150", "--warmup", "0",
                             "--threads", "2", "--halo", "compared"},
                            dir_);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::size_t at = o.output.find("halo_speedup=");
  ASSERT_NE(at, std::string::npos) << o.output;
  EXPECT_GT(std::stod(o.output.substr(at + 13)), 0.0) << o.output;
  EXPECT_NE(o.output.find("candidates evaluated twice"), std::string::npos) << o.output;
  expect_refused({"bench", "run", "--scene", scene, "--halo", "sometimes"},
                 {"--halo", "sometimes", "measured"});
}

TEST_F(CliInputs, BenchRunWritesEveryTimedForcePass) {
  const std::string scene = std::string(GS_SOURCE_DIR) + "/data/bench/packed_4100.json";
  const std::string csv = dir_ + "/passes.csv";
  const Outcome o = run_cli({"bench", "run", "--scene", scene, "--steps", "40", "--warmup", "5",
                             "--threads", "2", "--pass-times", csv},
                            dir_);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("force passes: median"), std::string::npos) << o.output;
  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "pass,pass_s,laid_out,halo,run0_start_s,run0_end_s,run1_start_s,run1_end_s");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    // pass, its time, two flags and each run's start and end: both runs ran.
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 7) << line;
    EXPECT_EQ(line.find(",,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 40u);  // one force pass per timed step
}

}  // namespace
}  // namespace gs::cli
