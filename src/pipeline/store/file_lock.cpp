#include "pipeline/store/file_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <utility>

#include "core/error.hpp"

namespace gs::pipeline {

std::string describe_this_process(const std::string& command) {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "?");
  return msg("grainsweep ", command, " (pid ", ::getpid(), " on ", host, ")");
}

FileLock::FileLock(std::string path, bool read_only_ok) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ >= 0) return;
  const int err = errno;
  if (read_only_ok && (err == EACCES || err == EROFS || err == EPERM)) {
    fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ >= 0 || errno == ENOENT) return;  // absent in a read-only cache: nothing to lock
  }
  throw InputError(msg("cannot open the lock file ", path_, ": ", std::strerror(err)));
}

FileLock::~FileLock() {
  close();
}

FileLock::FileLock(FileLock&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      locked_(std::exchange(o.locked_, false)),
      path_(std::move(o.path_)) {}

FileLock& FileLock::operator=(FileLock&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = std::exchange(o.fd_, -1);
    locked_ = std::exchange(o.locked_, false);
    path_ = std::move(o.path_);
  }
  return *this;
}

void FileLock::close() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
  fd_ = -1;
  locked_ = false;
}

bool FileLock::try_lock(Mode mode) {
  if (fd_ < 0) {
    GS_ASSERT(mode == Mode::shared, "exclusive lock without a lock file: ", path_);
    return locked_ = true;
  }
  const int op = (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  while (::flock(fd_, op) != 0) {
    const int err = errno;
    if (err == EINTR) continue;
    if (err == EWOULDBLOCK) return false;
    if (err == ENOLCK || err == ENOSYS || err == EOPNOTSUPP)
      throw InputError(msg("cannot lock ", path_, ": ", std::strerror(err),
                           "; the cache's filesystem does not provide flock(2) locks (NFS "
                           "needs its lock service, Lustre the mount option -o flock; see "
                           "docs/cluster.md)"));
    throw InputError(msg("cannot lock ", path_, ": ", std::strerror(err)));
  }
  return locked_ = true;
}

bool FileLock::lock(Mode mode, const std::atomic<bool>* interrupt) {
  while (!try_lock(mode)) {
    if (interrupt && interrupt->load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

void FileLock::unlock() {
  if (fd_ >= 0 && locked_) (void)::flock(fd_, LOCK_UN);
  locked_ = false;
}

std::string FileLock::holder() const {
  if (fd_ < 0) return "another grainsweep process";
  char buffer[512] = {};
  const ssize_t n = ::pread(fd_, buffer, sizeof buffer - 1, 0);
  std::string text = n > 0 ? std::string(buffer, std::size_t(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? "another grainsweep process" : text;
}

void FileLock::write_holder(const std::string& text) {
  if (fd_ < 0) return;
  const std::string line = text + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, line.data(), line.size(), 0);
}

}  // namespace gs::pipeline
