// Checkpoints: bitwise round trip of the whole DemState, bitwise resume (run N == run k,
// checkpoint, resume, run N - k), rejection of corrupt, truncated, foreign and other-version
// files, and atomic replacement.

#include "io/hdf5/checkpoint.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/h5_handle.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using namespace gs::dem;
using test::expect_bitwise_equal;
using test::ScratchDir;

constexpr std::int64_t kWarmupSteps = 12000;  // compacted, contacts with history (see fixture)
constexpr std::int64_t kResumeSteps = 3000;

/// The fixture packing after kWarmupSteps steps, computed once per process.
const DemState& compacted() {
  static const DemState state = [] {
    DemState s = test::make_packing();
    Stepper(s, 1).run(kWarmupSteps);
    return s;
  }();
  return state;
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string error_of(const std::string& path) {
  try {
    read_checkpoint(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, FixtureHasLiveContactHistory) {
  // The round-trip tests below are only meaningful if there is history to lose.
  const DemState& s = compacted();
  int sticking = 0, slipping = 0, wall_touching = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    sticking += s.pairs.status[k] == ContactStatus::sticking;
    slipping += s.pairs.status[k] == ContactStatus::slipping;
  }
  for (int w = 0; w < 2; ++w)
    for (std::size_t k = 0; k < s.particles.size(); ++k)
      wall_touching += s.wall_contacts.status[w][k] != ContactStatus::open &&
                       s.wall_contacts.tangential_displacement[w][k].norm() > 0;
  EXPECT_GT(sticking, 10);
  EXPECT_GT(slipping, 10);
  EXPECT_GT(wall_touching, 5);
  EXPECT_GT(s.walls[1].contacts, 0);
  EXPECT_NE(std::get<ServoLaw>(s.walls[1].normal_law).integral, 0.0);
  EXPECT_NE(s.walls[0].x, 0.0);
  EXPECT_GT(s.rebuild_count, 10);
}

TEST(Checkpoint, RoundTripIsBitwise) {
  ScratchDir dir("checkpoint_round_trip");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  const DemState restored = read_checkpoint(path);
  expect_bitwise_equal(compacted(), restored);
}

TEST(Checkpoint, ResumeStepsBitwiseIdentically) {
  ScratchDir dir("checkpoint_resume");
  const std::string path = dir.file("state.h5");

  // Reference: one uninterrupted run of k + (N - k) steps.
  DemState reference = test::make_packing();
  Stepper(reference, 1).run(kWarmupSteps + kResumeSteps);

  // Run k, checkpoint, and continue the original with its own stepper...
  DemState original = test::make_packing();
  Stepper stepper(original, 1);
  stepper.run(kWarmupSteps);
  write_checkpoint(path, original);
  stepper.run(kResumeSteps);

  // ... and the restored copy with a fresh one.
  DemState resumed = read_checkpoint(path);
  Stepper(resumed, 1).run(kResumeSteps);

  EXPECT_EQ(resumed.step, kWarmupSteps + kResumeSteps);
  {
    SCOPED_TRACE("original vs resumed");
    expect_bitwise_equal(original, resumed);
  }
  {
    SCOPED_TRACE("reference vs resumed");
    expect_bitwise_equal(reference, resumed);
  }
}

// A run boundary rebuilds the thin contact list and so changes the displacement bound the
// stepper tracks; the Verlet list must still be rebuilt at the same steps (a rebuild wraps beads
// into the box, which changes the rounding of their pair geometry), or split runs drift apart.
TEST(Checkpoint, SplitRunsRebuildAtTheSameSteps) {
  for (const std::int64_t split : {1, 500, 7001, 12000}) {
    SCOPED_TRACE(split);
    DemState one = test::make_packing(), two = test::make_packing();
    Stepper(one, 1).run(split + 3000);
    Stepper stepper(two, 1);
    stepper.run(split);
    const std::int64_t rebuilds_at_split = two.rebuild_count;
    stepper.run(3000);
    EXPECT_GT(two.rebuild_count, rebuilds_at_split) << "no list rebuild after the split";
    expect_bitwise_equal(one, two);
  }
}

TEST(Checkpoint, SameStateGivesSameBytes) {
  // No timestamps in the file: an artifact store may compare or hash checkpoints by content.
  ScratchDir dir("checkpoint_deterministic");
  write_checkpoint(dir.file("a.h5"), compacted(), {{"k", 1}});
  write_checkpoint(dir.file("b.h5"), compacted(), {{"k", 1}});
  EXPECT_EQ(read_bytes(dir.file("a.h5")), read_bytes(dir.file("b.h5")));
}

TEST(Checkpoint, ConcurrentCallsAreSerialised) {
  // The Debian HDF5 is not thread-safe; the io layer's lock must make parallel use safe.
  ScratchDir dir("checkpoint_threads");
  std::vector<std::thread> threads;
  std::atomic<int> good{0};
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 5; ++k) {
        const std::string path = dir.file(msg("t", t, ".h5"));
        write_checkpoint(path, compacted());
        good += test::differences(compacted(), read_checkpoint(path)).empty();
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(good, 20);
}

TEST(Checkpoint, UnsteppedStateRoundTripsAndSteps) {
  // Before the first step: no list, no wall contacts, forces not evaluated (empty datasets).
  ScratchDir dir("checkpoint_unstepped");
  const std::string path = dir.file("state.h5");
  DemState fresh = test::make_packing();
  ASSERT_FALSE(fresh.forces_valid);
  ASSERT_TRUE(fresh.pairs.first_of.empty());
  write_checkpoint(path, fresh);
  DemState restored = read_checkpoint(path);
  expect_bitwise_equal(fresh, restored);
  Stepper(fresh, 1).run(2000);
  Stepper(restored, 1).run(2000);
  expect_bitwise_equal(fresh, restored);
}

TEST(Checkpoint, EmptyStateRoundTrips) {
  ScratchDir dir("checkpoint_empty");
  const std::string path = dir.file("state.h5");
  DemState empty;
  empty.time = 1.5e-3;
  empty.step = 42;
  write_checkpoint(path, empty);
  expect_bitwise_equal(empty, read_checkpoint(path));
}

/// A period servo part-way through its window: three of floor(2.5) + 1 = 3 entries filled.
PeriodServoLaw period_servo(double period_steps) {
  PeriodServoLaw s;
  s.target_stress = 6.95e5;
  s.compliance = 1.3e-11;
  s.period_steps = period_steps;
  s.history = {6.9e5, 7.01e5, 6.97e5};
  s.filled = 3;
  s.next = 1;
  s.sum = 6.9e5 + 7.01e5 + 6.97e5;
  s.integral = -2.5e-3;
  return s;
}

TEST(Checkpoint, APeriodServoWhoseRingDoesNotFitItsPeriodIsRefused) {
  ScratchDir dir("checkpoint_period_servo");
  const std::string path = dir.file("state.h5");
  DemState s;
  s.walls[0].normal_law = period_servo(7.0);  // needs 8 entries, holds 3
  write_checkpoint(path, s);
  const std::string message = error_of(path);
  EXPECT_NE(message.find("history holds 3 stresses"), std::string::npos) << message;
  EXPECT_NE(message.find("= 8"), std::string::npos) << message;
}

TEST(Checkpoint, EveryMotionLawRoundTrips) {
  ScratchDir dir("checkpoint_laws");
  const std::vector<MotionLaw> laws = {FixedLaw{},
                                       ConstantVelocityLaw{1e-3, -0.25, 2e-4},
                                       RampLaw{{0.0, 1e-4, 3e-4}, {0.0, 5e-6, -1e-6}},
                                       SineLaw{4e-3, 1e-7, 6283.185307179586, 1e-5, -0.5},
                                       TriangleLaw{2e-3, 0.01, 1e-3, 5e-4},
                                       ServoLaw{7e5, 3.0, 0.02, 40.0, -1.25e-4},
                                       period_servo(2.5)};
  ASSERT_EQ(laws.size(), std::variant_size_v<MotionLaw>);
  for (std::size_t k = 0; k < laws.size(); ++k) {
    DemState s;
    s.walls[0].normal_law = laws[k];
    s.walls[1].tangential_law = laws[k];
    s.walls[1].normal_law = laws[(k + 1) % laws.size()];
    const std::string path = dir.file("law" + std::to_string(k) + ".h5");
    write_checkpoint(path, s);
    const DemState r = read_checkpoint(path);
    EXPECT_EQ(r.walls[0].normal_law.index(), k);
    expect_bitwise_equal(s, r);
  }
}

TEST(Checkpoint, ExtraJsonRoundTrips) {
  ScratchDir dir("checkpoint_extra");
  const std::string path = dir.file("state.h5");
  const nlohmann::json extra = {{"stage", "servo"},
                                {"progress", {{"done", 12000}, {"of", 15000}}},
                                {"pi", 3.141592653589793},
                                {"beyond_double", 9007199254740993LL},
                                {"text", "\xc2\xb5-strain"}};
  write_checkpoint(path, DemState{}, extra);
  nlohmann::json back;
  read_checkpoint(path, &back);
  EXPECT_EQ(back, extra);

  write_checkpoint(path, DemState{});
  read_checkpoint(path, &back);
  EXPECT_TRUE(back.is_null());

  // Beyond the 64 KiB that fit in an object header: HDF5 1.10 moves it to dense storage.
  const nlohmann::json big = {{"log", std::string(200000, 'x')}};
  write_checkpoint(path, DemState{}, big);
  read_checkpoint(path, &back);
  EXPECT_EQ(back, big);
}

TEST(Checkpoint, MissingFileThrowsNamingIt) {
  const std::string message = error_of("/nonexistent/dir/state.h5");
  EXPECT_NE(message.find("/nonexistent/dir/state.h5"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(Checkpoint, NonHdf5FileThrows) {
  ScratchDir dir("checkpoint_not_hdf5");
  const std::string path = dir.file("state.h5");
  write_bytes(path, {'n', 'o', 't', ' ', 'H', 'D', 'F', '5', '\n'});
  EXPECT_NE(error_of(path).find("cannot open the file as HDF5"), std::string::npos);
}

TEST(Checkpoint, TruncatedFileThrows) {
  ScratchDir dir("checkpoint_truncated");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  const std::vector<char> bytes = read_bytes(path);
  ASSERT_GT(bytes.size(), 4096u);
  for (std::size_t length :
       {std::size_t(0), std::size_t(1), std::size_t(8), std::size_t(512), bytes.size() / 4,
        bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
    const std::string cut = dir.file("cut.h5");
    write_bytes(cut, std::vector<char>(bytes.begin(), bytes.begin() + std::ptrdiff_t(length)));
    const std::string message = error_of(cut);
    EXPECT_NE(message.find(cut), std::string::npos) << "length " << length << ": " << message;
  }
}

/// File offset of the first chunk of a dataset, found with the C API.
haddr_t chunk_address(const std::string& file, const char* dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  hsize_t offset[2];
  unsigned filter_mask = 0;
  haddr_t address = HADDR_UNDEF;
  hsize_t size = 0;
  const hid_t space = H5Dget_space(d);
  H5Dget_chunk_info(d, space, 0, offset, &filter_mask, &address, &size);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return address;
}

TEST(Checkpoint, FlippedByteInDataThrowsNamingTheDataset) {
  ScratchDir dir("checkpoint_flip_data");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  const haddr_t address = chunk_address(path, "/particles/position");
  ASSERT_NE(address, HADDR_UNDEF);
  std::vector<char> bytes = read_bytes(path);
  bytes[address + 100] ^= 0x01;  // one bit of one coordinate
  write_bytes(path, bytes);
  const std::string message = error_of(path);
  EXPECT_NE(message.find("/particles/position"), std::string::npos) << message;
}

TEST(Checkpoint, FlippedByteInAttributeThrows) {
  // Scalars live in object headers: the material's Young's modulus is found by its bytes.
  ScratchDir dir("checkpoint_flip_attribute");
  const std::string path = dir.file("state.h5");
  DemState s;
  s.material.youngs_modulus = 12345.678901e6;
  write_checkpoint(path, s);
  std::vector<char> bytes = read_bytes(path);
  char pattern[8];
  std::memcpy(pattern, &s.material.youngs_modulus, 8);
  const auto hit = std::search(bytes.begin(), bytes.end(), pattern, pattern + 8);
  ASSERT_NE(hit, bytes.end());
  hit[3] ^= 0x10;
  write_bytes(path, bytes);
  EXPECT_NE(error_of(path), "");
}

TEST(Checkpoint, FlippedByteInLargeExtraThrows) {
  // An extra beyond 64 KiB lives in the attribute heap, whose blocks are checksummed as well.
  ScratchDir dir("checkpoint_flip_extra");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, DemState{}, nlohmann::json{{"log", std::string(200000, 'x')}});
  std::vector<char> bytes = read_bytes(path);
  const std::string run(1000, 'x');
  const auto hit = std::search(bytes.begin(), bytes.end(), run.begin(), run.end());
  ASSERT_NE(hit, bytes.end());
  hit[500] = 'y';
  write_bytes(path, bytes);
  nlohmann::json extra;
  EXPECT_THROW(read_checkpoint(path, &extra), InputError);
  EXPECT_NE(error_of(path).find("extra does not match its checksum"), std::string::npos);
}

TEST(Checkpoint, AnyFlippedByteIsDetectedOrHarmless) {
  // Never garbage: whichever byte is damaged, the read either throws InputError or returns the
  // original state exactly (bytes HDF5 never reads, such as unused space, are harmless).
  ScratchDir dir("checkpoint_flip_sweep");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  const std::vector<char> bytes = read_bytes(path);
  std::vector<std::size_t> offsets;
  for (std::size_t k = 0; k < std::min<std::size_t>(bytes.size(), 2048); k += 6)
    offsets.push_back(k);
  for (std::size_t k = 2048; k < bytes.size(); k += std::max<std::size_t>(1, bytes.size() / 300))
    offsets.push_back(k);
  const std::string damaged = dir.file("damaged.h5");
  int detected = 0, harmless = 0;
  for (std::size_t k : offsets) {
    std::vector<char> copy = bytes;
    copy[k] ^= char(0xA5);
    write_bytes(damaged, copy);
    try {
      const DemState r = read_checkpoint(damaged);
      const std::vector<std::string> d = test::differences(compacted(), r);
      EXPECT_TRUE(d.empty()) << "byte " << k << " flipped, read silently, differs in "
                             << test::join(d);
      ++harmless;
    } catch (const InputError&) {
      ++detected;
    }
  }
  EXPECT_GT(detected, int(offsets.size()) / 2);
  RecordProperty("detected", detected);
  RecordProperty("harmless", harmless);
}

TEST(Checkpoint, OtherSchemaVersionThrows) {
  ScratchDir dir("checkpoint_version");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  {
    const auto lock = h5::lock_library();
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t a = H5Aopen(f, "schema_version", H5P_DEFAULT);
    const std::int64_t version = kCheckpointSchemaVersion + 1;
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &version), 0);
    H5Aclose(a);
    H5Fclose(f);
  }
  const std::string message = error_of(path);
  EXPECT_NE(message.find("schema version " + std::to_string(kCheckpointSchemaVersion + 1)),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(Checkpoint, ForeignHdf5FileThrows) {
  ScratchDir dir("checkpoint_foreign");
  const std::string path = dir.file("other.h5");
  {
    const auto lock = h5::lock_library();
    H5Fclose(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  }
  EXPECT_NE(error_of(path).find("not a grainsweep checkpoint"), std::string::npos);
}

TEST(Checkpoint, InconsistentContentThrows) {
  // A file that is valid HDF5 but whose pair list indexes beyond the beads (a hand edit, or
  // another program's bug) is refused before the stepper could run off the arrays.
  ScratchDir dir("checkpoint_inconsistent");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  {
    const auto lock = h5::lock_library();
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "/pairs/j", H5P_DEFAULT);
    std::vector<std::int32_t> j(compacted().pairs.size());
    H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data());
    j[0] = 100000;
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j.data()), 0);
    H5Dclose(d);
    H5Fclose(f);
  }
  const std::string message = error_of(path);
  EXPECT_NE(message.find("inconsistent state"), std::string::npos) << message;
  EXPECT_NE(message.find("pairs.j[0]"), std::string::npos) << message;
}

TEST(Checkpoint, WrongShapeThrowsNamingDataset) {
  ScratchDir dir("checkpoint_shape");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  {
    const auto lock = h5::lock_library();
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "/particles/mass", H5P_DEFAULT);
    const hsize_t n = 3;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const double m[3] = {1, 2, 3};
    const hid_t d = H5Dcreate2(f, "/particles/mass", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, m);
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
  }
  const std::string message = error_of(path);
  EXPECT_NE(message.find("/particles/mass: has shape 3, expected 150"), std::string::npos)
      << message;
}

// --- Atomic writing ---------------------------------------------------------------------------

TEST(CheckpointAtomic, SuccessLeavesNoTemporary) {
  ScratchDir dir("atomic_success");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, compacted());
  write_checkpoint(path, compacted());  // replacing an existing file
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(CheckpointAtomic, FailedWriteKeepsExistingFile) {
  // A full disk, simulated with a file-size limit (which binds root as well): the new
  // checkpoint cannot be written, the old one stays as it was, and no temporary remains.
  ScratchDir dir("atomic_full_disk");
  const std::string path = dir.file("state.h5");
  DemState old_state = test::make_packing();
  write_checkpoint(path, old_state);
  const std::vector<char> before = read_bytes(path);

  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto saved_handler = signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    write_checkpoint(path, compacted());
  } catch (const InputError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  signal(SIGXFSZ, saved_handler);

  EXPECT_NE(message.find(temporary_path(path)), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(temporary_path(path)));
  EXPECT_EQ(read_bytes(path), before);
  expect_bitwise_equal(old_state, read_checkpoint(path));
}

TEST(CheckpointAtomic, MissingDirectoryThrows) {
  ScratchDir dir("atomic_missing_dir");
  const std::string path = dir.file("no/such/dir/state.h5");
  EXPECT_THROW(write_checkpoint(path, compacted()), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("no")));
}

TEST(CheckpointAtomic, UnwritableDirectoryKeepsExistingFile) {
  if (geteuid() == 0)
    GTEST_SKIP() << "root ignores directory permissions (covered by the "
                    "file-size-limit test instead)";
  ScratchDir dir("atomic_unwritable");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, test::make_packing());
  const std::vector<char> before = read_bytes(path);
  std::filesystem::permissions(
      dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_THROW(write_checkpoint(path, compacted()), InputError);
  std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all);
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(path)));
}

TEST(CheckpointAtomic, InconsistentStateIsRefusedBeforeWriting) {
  ScratchDir dir("atomic_inconsistent");
  const std::string path = dir.file("state.h5");
  write_checkpoint(path, test::make_packing());
  const std::vector<char> before = read_bytes(path);
  DemState broken = compacted();
  broken.pairs.status.pop_back();
  try {
    write_checkpoint(path, broken);
    ADD_FAILURE() << "an inconsistent state was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pairs.status"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(temporary_path(path)));
}

}  // namespace
}  // namespace gs::io
