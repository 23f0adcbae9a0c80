#pragma once
// An advisory flock(2) on one file, the primitive under the cache's locks (CacheLock for the
// whole cache, EntryLock for one node). The kernel drops a flock when its holder exits, even by
// SIGKILL, so a killed process never leaves a stale lock behind.
//
// Shared filesystems (docs/cluster.md): on NFS (v3 with lockd, v4) Linux emulates flock with a
// whole-file POSIX lock, which every client sees; on Lustre flock is coherent across clients only
// when the filesystem is mounted with `-o flock`; CephFS and GPFS lock across nodes; BeeGFS needs
// tuneUseGlobalFileLocks. An NFS emulation has POSIX semantics inside one process: two
// descriptors of one file do not exclude each other and closing either drops the lock. So one
// process opens each lock file once (EntryLock keeps a registry) and closes it only to unlock.
// A filesystem that refuses flock (ENOLCK, ENOSYS, EOPNOTSUPP) is an error that names it.

#include <atomic>
#include <string>

namespace gs::pipeline {

class FileLock {
 public:
  enum class Mode { exclusive, shared };

  FileLock() = default;
  /// Opens `path` for locking, creating it when absent. With `read_only_ok`, a file that cannot
  /// be opened for writing (read-only cache) is opened read-only; if it does not exist and cannot
  /// be created, the lock is `absent()` and locks nothing (only shared locks may be taken then).
  FileLock(std::string path, bool read_only_ok);
  ~FileLock();
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  /// True when locked; false when another process holds a conflicting lock.
  bool try_lock(Mode mode);
  /// Waits for the lock, polling every 0.2 s; false when `interrupt` rose first.
  bool lock(Mode mode, const std::atomic<bool>* interrupt = nullptr);
  void unlock();
  bool locked() const { return locked_; }
  bool absent() const { return fd_ < 0; }
  const std::string& path() const { return path_; }

  /// The holder's description written in the file (an exclusive holder writes its own).
  std::string holder() const;
  void write_holder(const std::string& text);

 private:
  void close();
  int fd_ = -1;
  bool locked_ = false;
  std::string path_;
};

/// "grainsweep <command> (pid <pid> on <host>)".
std::string describe_this_process(const std::string& command);

}  // namespace gs::pipeline
