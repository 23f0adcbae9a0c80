#pragma once
// The cache directory (default ./grainsweep-cache):
//   entries/<key[0:2]>/<key>/  one finished node: manifest.json + data.h5 (+ state.h5,
//                              snapshot.h5, snapshot.xdmf)
//   partial/<key>/             checkpoints of a node still running or interrupted
//   tmp/                       entries under construction
//   lock                       see CacheLock
// An entry is built in tmp/ and renamed into entries/ in one step (rename(2) of a directory is
// atomic), so an entry is either absent or complete. Its manifest lists every file with its size
// and SHA-256, and the manifest carries the SHA-256 of its own canonical form; all of it is
// verified before an entry is used. A corrupt or truncated entry is reported, removed and
// recomputed, never used.

#include <nlohmann/json.hpp>

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace gs::pipeline {

class CacheStore {
 public:
  explicit CacheStore(std::string root);

  const std::string& root() const { return root_; }
  bool exists() const;
  /// Creates the directory layout (only `run` does this, and only after validation).
  void create() const;

  std::string entry_dir(const std::string& key) const;
  std::string partial_dir(const std::string& key) const;

  enum class State { missing, valid, corrupt };
  struct Check {
    State state = State::missing;
    std::string problem;  ///< for corrupt entries: what is wrong, as a sentence
  };
  /// Verifies the entry: manifest parses, names this key, carries a matching self-checksum,
  /// and every listed file exists with its size and SHA-256. A valid result is remembered for the
  /// life of this object (files of a valid entry are never rewritten).
  Check check(const std::string& key) const;

  /// check(); a corrupt entry is reported through `warn` and removed. True when valid.
  bool lookup(const std::string& key, const std::string& label);

  /// A new, empty staging directory for `key`.
  std::string stage(const std::string& key) const;
  /// Checksums every file in `staging`, writes the manifest (`info` plus the file list and
  /// key), and renames the directory into entries/. Thread-safe for distinct keys.
  void commit(const std::string& staging, const std::string& key, nlohmann::json info);
  void discard(const std::string& staging) const;

  /// The manifest of a valid entry.
  nlohmann::json manifest(const std::string& key) const;
  std::vector<std::string> entry_keys() const;
  void remove_entry(const std::string& key);
  std::vector<std::string> partial_keys() const;
  void remove_partial(const std::string& key) const;
  /// Removes what killed processes left in tmp/ (call only under the exclusive lock).
  void clean_tmp() const;

  /// Where problems are reported (default: stderr).
  std::function<void(const std::string&)> warn;

 private:
  std::string temporary_name(const std::string& key) const;
  std::string root_;
  mutable std::mutex mutex_;
  mutable std::set<std::string> verified_;
};

}  // namespace gs::pipeline
