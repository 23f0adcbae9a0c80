#pragma once
// The whole cache, several processes on one or many machines: `run`, `node` and `export` share
// DIR/lock, `gc` takes it exclusively (it removes entries, so nobody may be reading or writing
// one). Who computes which node is decided per entry (EntryLock), not here. See FileLock for the
// filesystems on which this holds across machines.

#include <string>

#include "pipeline/store/file_lock.hpp"

namespace gs::pipeline {

class CacheLock {
 public:
  using Mode = FileLock::Mode;

  /// Locks `cache_dir` (which must exist). When another process holds a conflicting lock: with
  /// `wait`, blocks (after saying so on stderr); without, throws gs::InputError naming the
  /// holder. A shared lock on a read-only cache whose lock file cannot be opened for writing
  /// is taken on a read-only descriptor (or, without a lock file, not at all).
  CacheLock(const std::string& cache_dir, Mode mode, bool wait, const std::string& command);
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  FileLock lock_;
};

}  // namespace gs::pipeline
