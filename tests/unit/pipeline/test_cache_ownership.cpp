// The cache owns only what it created: run, node, gc and status refuse a directory that is not a
// cache (a user's folder with a tmp/ in it, the root, '', home, a symbolic link to such a place,
// a place inside another cache), and nothing outside the cache's own folders is removed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/store/cache_directory.hpp"
#include "pipeline/store/cache_store.hpp"
#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;

class Ownership : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    nlohmann::json doc = test::one_stress_workflow(3);
    doc["sweeps"][0]["amplitudes"] = {2e-7};
    workflow_ = test::write_json(dir_ + "/tiny.json", doc);
  }

  /// A user's folder: notes and a project under tmp/, as in the report that found the loss.
  std::string user_folder(const std::string& name) {
    const std::string d = dir_ + "/" + name;
    fs::create_directories(d + "/tmp/project");
    std::ofstream(d + "/tmp/notes.txt") << "my notes\n";
    std::ofstream(d + "/tmp/project/main.c") << "int main() { return 0; }\n";
    std::ofstream(d + "/readme.txt") << "mine\n";
    return d;
  }
  void expect_untouched(const std::string& d) {
    EXPECT_EQ(test::read_file(d + "/tmp/notes.txt"), "my notes\n");
    EXPECT_EQ(test::read_file(d + "/tmp/project/main.c"), "int main() { return 0; }\n");
    EXPECT_EQ(test::read_file(d + "/readme.txt"), "mine\n");
    EXPECT_FALSE(fs::exists(d + "/" + kCacheMarkerFile));
    EXPECT_FALSE(fs::exists(d + "/entries"));
  }

  /// Runs every command that takes --cache on `cache`: each must refuse (exit 2) and say why.
  void expect_all_refuse(const std::string& cache, const std::string& reason) {
    const std::vector<std::vector<std::string>> commands = {
        {"run", workflow_, "--cache", cache, "-q"},
        {"node", workflow_, "packing/s3", "--cache", cache},
        {"gc", workflow_, "--cache", cache},
        {"status", workflow_, "--cache", cache},
        {"export", workflow_, "--cache", cache, "--to", dir_ + "/export"}};
    for (const auto& args : commands) {
      const std::string log = dir_ + "/" + args[0] + ".log";
      fs::remove(log);
      EXPECT_EQ(test::run_grainsweep(args, log), 2) << args[0] << ": " << test::read_file(log);
      const std::string text = test::read_file(log);
      EXPECT_NE(text.find("--cache"), std::string::npos) << args[0] << ": " << text;
      EXPECT_NE(text.find(reason), std::string::npos) << args[0] << ": " << text;
    }
  }

  std::string dir_, workflow_;
};

TEST_F(Ownership, UserFolderWithTmpIsRefusedAndKept) {
  const std::string d = user_folder("user");
  expect_all_refuse(d, "not a grainsweep cache");
  expect_untouched(d);
}

TEST_F(Ownership, RootEmptyStringAndHomeAreRefused) {
  expect_all_refuse("/", "the filesystem root");
  expect_all_refuse("", "--cache is empty");
  EXPECT_FALSE(fs::exists("/" + std::string(kCacheMarkerFile)));
  // Home, even when empty.
  const std::string home = dir_ + "/home";
  fs::create_directories(home);
  const char* old = std::getenv("HOME");
  const std::string saved = old ? old : "";
  ::setenv("HOME", home.c_str(), 1);
  expect_all_refuse(home, "the home directory");
  if (old)
    ::setenv("HOME", saved.c_str(), 1);
  else
    ::unsetenv("HOME");
  EXPECT_TRUE(fs::is_empty(home));
  EXPECT_THROW(prepare_cache_directory("/usr", CacheAccess::read, nullptr), InputError);
  EXPECT_THROW(prepare_cache_directory("/tmp", CacheAccess::write, nullptr), InputError);
}

TEST_F(Ownership, SymbolicLinksAreFollowedToTheRealPlace) {
  // A link to a user's folder is that folder: refused.
  const std::string d = user_folder("elsewhere");
  fs::create_directory_symlink(d, dir_ + "/link");
  expect_all_refuse(dir_ + "/link", "not a grainsweep cache");
  expect_untouched(d);
  fs::create_directory_symlink("/", dir_ + "/to-root");
  expect_all_refuse(dir_ + "/to-root", "the filesystem root");
  // A link to a cache is that cache: it works.
  const std::string log = dir_ + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", dir_ + "/real-cache", "-q"}, log), 0)
      << test::read_file(log);
  fs::create_directory_symlink(dir_ + "/real-cache", dir_ + "/cache-link");
  EXPECT_EQ(test::run_grainsweep({"status", workflow_, "--cache", dir_ + "/cache-link"}, log), 0);
  // A cache whose tmp/ is a link to a user's folder: refused before anything is cleaned, even
  // though the folder holds a file named like a staging directory.
  const std::string victim = user_folder("victim");
  const std::string staged_name = sha256_hex("x") + ".host.1.0";
  std::ofstream(victim + "/tmp/" + staged_name) << "looks like the cache's\n";
  fs::rename(dir_ + "/real-cache/tmp", dir_ + "/real-cache/tmp.moved");
  fs::create_directory_symlink(victim + "/tmp", dir_ + "/real-cache/tmp");
  for (const char* command : {"run", "gc"}) {
    const std::string l = dir_ + "/" + command + "-link.log";
    EXPECT_EQ(test::run_grainsweep({command, workflow_, "--cache", dir_ + "/real-cache"}, l), 2)
        << test::read_file(l);
    EXPECT_NE(test::read_file(l).find("is a symbolic link"), std::string::npos)
        << test::read_file(l);
  }
  expect_untouched(victim);
  EXPECT_TRUE(fs::exists(victim + "/tmp/" + staged_name));
}

TEST_F(Ownership, NestedCachesAreRefusedAndNeverCleanedAway) {
  const std::string outer = dir_ + "/outer", log = dir_ + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", outer, "-q"}, log), 0)
      << test::read_file(log);
  for (const std::string& inner : {outer + "/inner", outer + "/tmp/inner", outer + "/entries/x"}) {
    fs::remove(log);
    EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", inner, "-q"}, log), 2) << inner;
    EXPECT_NE(test::read_file(log).find("is inside the cache"), std::string::npos)
        << test::read_file(log);
    EXPECT_FALSE(fs::exists(inner));
  }
  // The other way round: a folder holding a cache is not itself a cache.
  const std::string parent = dir_ + "/parent";
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", parent + "/cache", "-q"}, log), 0);
  expect_all_refuse(parent, "not a grainsweep cache");
  // A cache someone put into another cache's tmp/ (by hand) survives that cache's gc and run.
  fs::copy(parent + "/cache", outer + "/tmp/planted", fs::copy_options::recursive);
  EXPECT_EQ(test::run_grainsweep({"gc", workflow_, "--cache", outer}, log), 0)
      << test::read_file(log);
  EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", outer, "-q"}, log), 0);
  EXPECT_TRUE(fs::exists(outer + "/tmp/planted/" + kCacheMarkerFile));
  EXPECT_EQ(test::files_under(outer + "/tmp/planted"), test::files_under(parent + "/cache"));
}

TEST_F(Ownership, EmptyDirectoryBecomesACacheAndAnOldCacheIsAdopted) {
  const std::string empty = dir_ + "/empty", log = dir_ + "/log.txt";
  fs::create_directories(empty);
  ASSERT_EQ(test::run_grainsweep({"run", workflow_, "--cache", empty, "-q"}, log), 0)
      << test::read_file(log);
  EXPECT_TRUE(fs::exists(empty + "/" + kCacheMarkerFile));
  // A cache made before the marker existed holds only entries/, partial/, tmp/ and lock.
  const std::string old = dir_ + "/old";
  fs::copy(empty, old, fs::copy_options::recursive);
  for (const char* extra : {kCacheMarkerFile, "locks", "slurm"}) fs::remove_all(old + "/" + extra);
  EXPECT_EQ(test::run_grainsweep({"status", workflow_, "--cache", old}, log), 0);
  EXPECT_FALSE(fs::exists(old + "/" + kCacheMarkerFile));  // reading writes nothing
  fs::remove(log);
  EXPECT_EQ(test::run_grainsweep({"run", workflow_, "--cache", old}, log), 0);
  EXPECT_TRUE(fs::exists(old + "/" + kCacheMarkerFile));
  EXPECT_NE(test::read_file(log).find("adopted the cache"), std::string::npos)
      << test::read_file(log);
  EXPECT_NE(test::read_file(log).find("nodes run: 0, reused from cache: 9"), std::string::npos)
      << test::read_file(log);
}

TEST_F(Ownership, AMarkerFromANewerFormatOrAnotherProgramIsRefused) {
  const std::string d = dir_ + "/other";
  fs::create_directories(d);
  std::ofstream(d + "/" + kCacheMarkerFile) << R"({"format": "something-else"})";
  EXPECT_THROW(prepare_cache_directory(d, CacheAccess::write, nullptr), InputError);
  std::ofstream(d + "/" + kCacheMarkerFile)
      << R"({"format": "grainsweep-cache", "format_version": 99})";
  try {
    prepare_cache_directory(d, CacheAccess::read, nullptr);
    FAIL() << "a newer format was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format version 99"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::pipeline
