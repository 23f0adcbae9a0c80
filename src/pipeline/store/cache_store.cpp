#include "pipeline/store/cache_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "pipeline/hash/canonical_json.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/provenance.hpp"
#include "pipeline/store/entry_lock.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr const char* kManifest = "manifest.json";

std::string self_checksum(Json manifest) {
  manifest.erase("manifest_sha256");
  return sha256_hex(canonical_dump(manifest));
}

bool is_key(const std::string& name) {
  if (name.size() != 64) return false;
  for (char c : name)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

CacheStore::CacheStore(std::string root) : root_(std::move(root)) {
  warn = [](const std::string& text) { std::fprintf(stderr, "grainsweep: %s\n", text.c_str()); };
}

bool CacheStore::exists() const {
  return fs::is_directory(root_);
}

void CacheStore::open(CacheAccess access) const {
  prepare_cache_directory(root_, access, warn);
}

std::string CacheStore::entry_dir(const std::string& key) const {
  return root_ + "/entries/" + key.substr(0, 2) + "/" + key;
}

std::string CacheStore::partial_dir(const std::string& key) const {
  return root_ + "/partial/" + key;
}

CacheStore::Check CacheStore::check(const std::string& key) const {
  {
    std::lock_guard<std::mutex> guard(mutex_);
    if (verified_.count(key)) return {State::valid, ""};
  }
  const std::string dir = entry_dir(key);
  if (!fs::is_directory(dir)) return {State::missing, ""};
  auto corrupt = [&](const std::string& what) {
    return Check{State::corrupt, msg("cache entry ", dir, " is corrupt: ", what)};
  };
  Json m;
  {
    std::ifstream in(dir + "/" + kManifest, std::ios::binary);
    if (!in) return corrupt("manifest.json is missing");
    try {
      m = Json::parse(in);
    } catch (const Json::exception& e) {
      return corrupt(msg("manifest.json does not parse (", e.what(), ")"));
    }
  }
  try {
    if (!m.is_object() || m.value("key", "") != key)
      return corrupt("the manifest names another key");
    if (m.value("manifest_sha256", "") != self_checksum(m))
      return corrupt("the manifest's own checksum does not match its contents");
    for (const auto& [name, f] : m.at("files").items()) {
      const std::string path = dir + "/" + name;
      std::error_code ec;
      const auto bytes = fs::file_size(path, ec);
      if (ec) return corrupt(msg(name, " is missing"));
      if (bytes != f.at("bytes").get<std::uintmax_t>())
        return corrupt(msg(name, " has ", bytes, " bytes, the manifest recorded ",
                           f.at("bytes").get<std::uintmax_t>(), " (truncated or overwritten)"));
      const std::string sum = sha256_file_hex(path);
      if (sum != f.at("sha256").get<std::string>())
        return corrupt(msg(name, " has SHA-256 ", sum.substr(0, 16), "..., the manifest recorded ",
                           f.at("sha256").get<std::string>().substr(0, 16), "..."));
    }
  } catch (const Json::exception& e) {
    return corrupt(msg("the manifest lacks a field (", e.what(), ")"));
  } catch (const InputError& e) {
    return corrupt(e.what());
  }
  std::lock_guard<std::mutex> guard(mutex_);
  verified_.insert(key);
  return {State::valid, ""};
}

bool CacheStore::lookup(const std::string& key, const std::string& label) {
  const Check c = check(key);
  if (c.state == State::corrupt) {
    warn(msg(c.problem, "; node ", label, " will be recomputed"));
    remove_entry(key);
  }
  return c.state == State::valid;
}

std::string CacheStore::temporary_name(const std::string& key) const {
  static std::atomic<long> counter{0};
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "host");
  return msg(root_, "/tmp/", key, ".", host, ".", ::getpid(), ".", counter++);
}

std::string CacheStore::stage(const std::string& key) const {
  const std::string dir = temporary_name(key);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void CacheStore::commit(const std::string& staging, const std::string& key, Json info) {
  Json files = Json::object();
  for (const auto& e : fs::directory_iterator(staging)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    files[name] = {{"bytes", fs::file_size(e.path())},
                   {"sha256", sha256_file_hex(e.path().string())}};
  }
  info["provenance"] = provenance();
  info["format"] = "grainsweep-cache-entry";
  info["format_version"] = 1;
  info["key"] = key;
  info["files"] = files;
  info["manifest_sha256"] = self_checksum(info);
  io::write_text_atomically(staging + "/" + kManifest, info.dump(2) + '\n');
  sync_directory(staging);
  const std::string target = entry_dir(key);
  fs::create_directories(fs::path(target).parent_path());
  std::error_code ec;
  fs::rename(staging, target, ec);
  if (ec) {
    // Another writer finished the same key first (same inputs, same result): keep theirs.
    if (fs::is_directory(target)) {
      discard(staging);
      return;
    }
    throw InputError(
        msg("cannot move the finished entry ", staging, " to ", target, ": ", ec.message()));
  }
  sync_directory(fs::path(target).parent_path().string());
}

void CacheStore::discard(const std::string& staging) const {
  std::error_code ec;
  fs::remove_all(staging, ec);
}

Json CacheStore::manifest(const std::string& key) const {
  std::ifstream in(entry_dir(key) + "/" + kManifest, std::ios::binary);
  if (!in) throw InputError(msg("cache entry ", entry_dir(key), " has no manifest"));
  return Json::parse(in);
}

std::vector<std::string> CacheStore::entry_keys() const {
  std::vector<std::string> keys;
  const fs::path entries = root_ + "/entries";
  if (!fs::is_directory(entries)) return keys;
  for (const auto& shard : fs::directory_iterator(entries))
    if (shard.is_directory() && !shard.is_symlink() && shard.path().filename().string().size() == 2)
      for (const auto& e : fs::directory_iterator(shard.path()))
        if (e.is_directory() && !e.is_symlink() && is_key(e.path().filename().string()))
          keys.push_back(e.path().filename().string());
  std::sort(keys.begin(), keys.end());
  return keys;
}

void CacheStore::remove_entry(const std::string& key) {
  {
    std::lock_guard<std::mutex> guard(mutex_);
    verified_.erase(key);
  }
  const std::string dir = entry_dir(key);
  if (!fs::exists(fs::symlink_status(dir))) return;
  // Out of entries/ first, in one rename, so that no half-deleted entry is ever visible.
  fs::create_directories(root_ + "/tmp");
  const std::string doomed = temporary_name(key) + ".removed";
  std::error_code ec;
  fs::rename(dir, doomed, ec);
  fs::remove_all(ec ? fs::path(dir) : fs::path(doomed), ec);
}

std::vector<std::string> CacheStore::partial_keys() const {
  std::vector<std::string> keys;
  const fs::path partial = root_ + "/partial";
  if (!fs::is_directory(partial)) return keys;
  for (const auto& e : fs::directory_iterator(partial))
    if (e.is_directory() && !e.is_symlink() && is_key(e.path().filename().string()))
      keys.push_back(e.path().filename().string());
  std::sort(keys.begin(), keys.end());
  return keys;
}

void CacheStore::remove_partial(const std::string& key) const {
  std::error_code ec;
  fs::remove_all(partial_dir(key), ec);
}

void CacheStore::remove_lock_file(const std::string& key) const {
  std::error_code ec;
  fs::remove(root_ + "/locks/" + key, ec);
}

int CacheStore::clean_tmp() const {
  const fs::path tmp = root_ + "/tmp";
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(tmp, ec))) return 0;
  int removed = 0;
  std::vector<fs::path> candidates;
  for (const auto& e : fs::directory_iterator(tmp, ec)) {
    const std::string name = e.path().filename().string();
    // Only what stage() and remove_entry() make: <key>.<host>.<pid>.<n>[.removed]
    if (name.size() > 65 && name[64] == '.' && is_key(name.substr(0, 64)))
      candidates.push_back(e.path());
  }
  for (const fs::path& p : candidates) {
    EntryLock lock(root_, p.filename().string().substr(0, 64));
    if (!lock.try_lock("")) continue;  // its writer is alive
    fs::remove_all(p, ec);
    removed += !ec;
  }
  return removed;
}

}  // namespace gs::pipeline
