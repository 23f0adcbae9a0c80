// The cache store: atomic entries, checksums verified on read, corrupt entries refused, locks.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/artifact.hpp"
#include "pipeline/store/cache_lock.hpp"
#include "pipeline/store/cache_store.hpp"
#include "pipeline/store/entry_lock.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

const std::string kKey = sha256_hex("an entry");

Artifact sample_artifact() {
  Artifact a;
  a.summary = {{"answer", 42}, {"stress", 1e5}};
  // Values with all 64 bits significant, to check the round trip is bitwise.
  a.add_table("t", {{"x", "y"}, {"m", "Pa"}, {{0.1, 1.0 / 3.0, -2.5e-300}, {1e300, 7.0, 0.0}}});
  return a;
}

void commit_sample(CacheStore& store) {
  const std::string staging = store.stage(kKey);
  write_artifact_file(staging + "/" + kDataFile, sample_artifact());
  std::ofstream(staging + "/extra.txt") << "some bytes\n";
  store.commit(staging, kKey, {{"label", "test"}});
}

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    store_ = std::make_unique<CacheStore>(dir_ + "/cache");
    store_->open(CacheAccess::write);
    store_->warn = [this](const std::string& w) { warnings_.push_back(w); };
  }
  /// A new store object: forgets what the first one verified.
  std::unique_ptr<CacheStore> reopen() {
    auto s = std::make_unique<CacheStore>(dir_ + "/cache");
    s->warn = [this](const std::string& w) { warnings_.push_back(w); };
    return s;
  }
  std::string dir_;
  std::unique_ptr<CacheStore> store_;
  std::vector<std::string> warnings_;
};

TEST_F(Store, CommittedEntryIsValidAndReadsBackBitwise) {
  EXPECT_EQ(store_->check(kKey).state, CacheStore::State::missing);
  commit_sample(*store_);
  EXPECT_EQ(reopen()->check(kKey).state, CacheStore::State::valid);
  const Artifact a = load_entry_artifact(*store_, kKey);
  EXPECT_EQ(a.summary.at("answer"), 42);
  const Artifact b = sample_artifact();
  EXPECT_EQ(a.table("t").columns, b.table("t").columns);
  EXPECT_EQ(a.table("t").units, b.table("t").units);
  EXPECT_TRUE(fs::is_empty(dir_ + "/cache/tmp"));
  EXPECT_EQ(store_->entry_keys(), std::vector<std::string>{kKey});
}

TEST_F(Store, FlippedByteIsDetectedReportedAndRemoved) {
  commit_sample(*store_);
  const std::string file = store_->entry_dir(kKey) + "/extra.txt";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(3);
    f.put('X');
  }
  auto s = reopen();
  const CacheStore::Check c = s->check(kKey);
  EXPECT_EQ(c.state, CacheStore::State::corrupt);
  EXPECT_NE(c.problem.find("extra.txt"), std::string::npos) << c.problem;
  EXPECT_NE(c.problem.find("SHA-256"), std::string::npos) << c.problem;
  EXPECT_FALSE(s->lookup(kKey, "node/x"));
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_NE(warnings_[0].find("node/x will be recomputed"), std::string::npos) << warnings_[0];
  EXPECT_FALSE(fs::exists(store_->entry_dir(kKey)));
}

TEST_F(Store, TruncatedDataFileIsCorrupt) {
  commit_sample(*store_);
  const std::string file = store_->entry_dir(kKey) + "/" + kDataFile;
  fs::resize_file(file, fs::file_size(file) / 2);
  const CacheStore::Check c = reopen()->check(kKey);
  EXPECT_EQ(c.state, CacheStore::State::corrupt);
  EXPECT_NE(c.problem.find("truncated"), std::string::npos) << c.problem;
}

TEST_F(Store, EditedManifestOrMissingFileIsCorrupt) {
  commit_sample(*store_);
  const std::string manifest = store_->entry_dir(kKey) + "/manifest.json";
  std::string text;
  {
    std::ifstream in(manifest);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("\"test\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "\"tEst\"");
  std::ofstream(manifest) << text;
  EXPECT_EQ(reopen()->check(kKey).state, CacheStore::State::corrupt);
  std::ofstream(manifest) << "{\"key\": ";  // truncated JSON
  EXPECT_EQ(reopen()->check(kKey).state, CacheStore::State::corrupt);
}

TEST_F(Store, SecondExclusiveLockFailsWithAClearMessage) {
  const std::string cache = dir_ + "/cache";
  CacheLock first(cache, CacheLock::Mode::exclusive, false, "gc");
  try {
    CacheLock second(cache, CacheLock::Mode::exclusive, false, "gc");
    FAIL() << "two exclusive locks";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("in use by"), std::string::npos) << m;
    EXPECT_NE(m.find("--wait"), std::string::npos) << m;
  }
  try {
    CacheLock shared(cache, CacheLock::Mode::shared, false, "run");
    FAIL() << "a shared lock beside an exclusive one";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("in use by grainsweep gc (pid"), std::string::npos) << m;
  }
}

TEST_F(Store, SharedLocksCoexist) {
  const std::string cache = dir_ + "/cache";
  CacheLock a(cache, CacheLock::Mode::shared, false, "export");
  EXPECT_NO_THROW(CacheLock(cache, CacheLock::Mode::shared, false, "export"));
}

TEST_F(Store, LeftoverStagingIsNeverAnEntry) {
  const std::string staging = store_->stage(kKey);
  write_artifact_file(staging + "/" + kDataFile, sample_artifact());
  // A process killed here leaves only tmp/: the key is still missing, and clean_tmp removes it.
  EXPECT_EQ(store_->check(kKey).state, CacheStore::State::missing);
  EXPECT_EQ(store_->clean_tmp(), 1);
  EXPECT_TRUE(fs::is_empty(dir_ + "/cache/tmp"));
}

TEST_F(Store, StagingOfALiveWriterAndForeignFilesInTmpStay) {
  // A writer holds its key's entry lock while it stages: clean_tmp (another run starting on the
  // same cache) must leave its directory alone, and anything not named like a staging dir.
  EntryLock writer(dir_ + "/cache", kKey);
  ASSERT_TRUE(writer.try_lock("test writer"));
  const std::string staging = store_->stage(kKey);
  std::ofstream(dir_ + "/cache/tmp/notes.txt") << "not the cache's\n";
  EXPECT_EQ(store_->clean_tmp(), 0);
  EXPECT_TRUE(fs::exists(staging));
  EXPECT_TRUE(fs::exists(dir_ + "/cache/tmp/notes.txt"));
}

TEST_F(Store, EntryLockExcludesOtherHoldersAndNamesTheHolder) {
  const std::string cache = dir_ + "/cache";
  EntryLock a(cache, kKey);
  ASSERT_TRUE(a.try_lock("grainsweep node (pid 1 on h) computing x"));
  EntryLock b(cache, kKey);  // same process: refused by the registry, without a second fd
  EXPECT_FALSE(b.try_lock("b"));
  EXPECT_EQ(b.holder(), "this process");
  std::string holder;
  EXPECT_TRUE(entry_busy(cache, kKey, &holder));
  // Another process (its own open file description) is refused and reads the holder's line.
  const pid_t child = ::fork();
  if (child == 0) {
    FileLock c(cache + "/locks/" + kKey, false);
    const bool taken = c.try_lock(FileLock::Mode::exclusive);
    const bool named = c.holder().find("computing x") != std::string::npos;
    ::_exit(!taken && named ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST_F(Store, EntryLockIsReleasedWhenItsHolderDies) {
  const std::string cache = dir_ + "/cache";
  const pid_t child = ::fork();
  if (child == 0) {
    EntryLock c(cache, kKey);
    (void)c.try_lock("doomed");
    ::pause();
    ::_exit(0);
  }
  ASSERT_TRUE(test::wait_for([&] { return entry_busy(cache, kKey, nullptr); }));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  EXPECT_FALSE(entry_busy(cache, kKey, nullptr));
}

}  // namespace
}  // namespace gs::pipeline
