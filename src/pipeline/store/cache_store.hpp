#pragma once
// The cache directory (default ./grainsweep-cache):
//   grainsweep-cache.json      the marker: this directory is a cache (see cache_directory.hpp)
//   entries/<key[0:2]>/<key>/  one finished node: manifest.json + data.h5 (+ state.h5,
//                              snapshot.h5, snapshot.xdmf)
//   partial/<key>/             checkpoints of a node still running or interrupted
//   tmp/<key>.<host>.<pid>.<n> entries under construction
//   locks/<key>                held by the process computing that node (EntryLock)
//   lock                       shared by run, node and export, exclusive for gc (CacheLock)
//   slurm/                     the Slurm coordinator's job records, scripts and logs
// An entry is built in tmp/ and renamed into entries/ in one step (rename(2) of a directory is
// atomic, also on NFS), so an entry is either absent or complete. Its manifest lists every file
// with its size and SHA-256, and the manifest carries the SHA-256 of its own canonical form; all
// of it is verified before an entry is used. A corrupt or truncated entry is reported, removed
// (by the holder of its entry lock) and recomputed, never used. Nothing outside entries/,
// partial/, tmp/ and locks/ is ever removed, and there only names the cache itself makes.

#include <nlohmann/json.hpp>

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "pipeline/store/cache_directory.hpp"

namespace gs::pipeline {

class CacheStore {
 public:
  explicit CacheStore(std::string root);

  const std::string& root() const { return root_; }
  bool exists() const;
  /// Checks that the directory is a cache (or may become one) before anything is read or
  /// written, and for CacheAccess::write creates the layout (see prepare_cache_directory).
  /// Throws gs::InputError naming --cache.
  void open(CacheAccess access) const;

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

  /// check(); a corrupt entry is reported through `warn` and removed. True when valid. Call
  /// only while holding the key's EntryLock (a reader that holds none uses check()).
  bool lookup(const std::string& key, const std::string& label);

  /// A new, empty staging directory for `key` (hold its EntryLock until commit or discard).
  std::string stage(const std::string& key) const;
  /// Checksums every file in `staging`, writes the manifest (`info` plus the file list and
  /// key), and renames the directory into entries/. Thread-safe for distinct keys.
  void commit(const std::string& staging, const std::string& key, nlohmann::json info);
  void discard(const std::string& staging) const;

  /// The manifest of a valid entry.
  nlohmann::json manifest(const std::string& key) const;
  std::vector<std::string> entry_keys() const;
  /// Removes an entry (hold its EntryLock, or the exclusive cache lock).
  void remove_entry(const std::string& key);
  std::vector<std::string> partial_keys() const;
  void remove_partial(const std::string& key) const;
  /// Removes the lock file of a key (only under the exclusive cache lock: nobody holds it).
  void remove_lock_file(const std::string& key) const;
  /// Removes what killed processes left in tmp/: staging directories whose key's entry lock is
  /// free (a live writer holds it). Anything in tmp/ not named like a staging directory stays.
  /// Returns how many were removed.
  int clean_tmp() const;

  /// Where problems are reported (default: stderr).
  std::function<void(const std::string&)> warn;

 private:
  std::string temporary_name(const std::string& key) const;
  std::string root_;
  mutable std::mutex mutex_;
  mutable std::set<std::string> verified_;
};

}  // namespace gs::pipeline
