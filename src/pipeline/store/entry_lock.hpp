#pragma once
// One node being computed: DIR/locks/<key>, held exclusively by the process that computes the
// node, from before it stages the entry until after it has committed it (or given up), and by
// whoever removes a corrupt entry or a leftover staging directory of that key. A process that
// finds the lock held knows that the node is being computed elsewhere, on this machine or on
// another one sharing the cache, and does not start it a second time. The lock file holds the
// holder's description ("grainsweep node (pid 123 on host7) ...") for messages.
//
// Within one process a key is locked through one EntryLock object at a time (a registry refuses
// a second one as busy), so that a lock file is opened once per process: with NFS's POSIX-style
// emulation of flock, a second descriptor would neither exclude nor survive the first.

#include <atomic>
#include <string>

#include "pipeline/store/file_lock.hpp"

namespace gs::pipeline {

class EntryLock {
 public:
  /// Prepares the lock of `key` in the cache at `cache_root`; nothing is locked yet.
  EntryLock(const std::string& cache_root, const std::string& key);
  ~EntryLock();
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

  /// Takes the lock if it is free (then writes `holder`, unless empty); false when it is held
  /// elsewhere.
  bool try_lock(const std::string& holder);
  /// Waits for it, polling; false when `interrupt` rose first.
  bool lock(const std::string& holder, const std::atomic<bool>* interrupt);
  bool locked() const { return file_.locked(); }
  /// Who holds it (after a failed try_lock).
  std::string holder() const;

 private:
  bool enter_registry();
  std::string path_;
  FileLock file_;
  bool registered_ = false;
  bool held_in_this_process_ = false;
};

/// True when some process holds the lock of `key` (a probe: takes and drops it when free).
bool entry_busy(const std::string& cache_root, const std::string& key, std::string* holder);

}  // namespace gs::pipeline
