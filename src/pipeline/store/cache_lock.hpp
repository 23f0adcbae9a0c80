#pragma once
// One cache directory, several processes: `run` and `gc` take the lock exclusively, `export`
// shares it. flock(2) on DIR/lock: the kernel releases it when the holder exits, even by SIGKILL,
// so a killed run never leaves a stale lock behind.

#include <string>

namespace gs::pipeline {

class CacheLock {
 public:
  enum class Mode { exclusive, shared };

  /// Locks `cache_dir` (which must exist). When another process holds a conflicting lock: with
  /// `wait`, blocks (after saying so on stderr); without, throws gs::InputError naming the
  /// holder's pid and command.
  CacheLock(const std::string& cache_dir, Mode mode, bool wait, const std::string& command);
  ~CacheLock();
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace gs::pipeline
