#include "pipeline/store/cache_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace gs::pipeline {

namespace {

std::string holder_of(int fd) {
  char buffer[256] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string text = n > 0 ? std::string(buffer, std::size_t(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? "another grainsweep process" : text;
}

}  // namespace

CacheLock::CacheLock(const std::string& dir, Mode mode, bool wait, const std::string& command) {
  const std::string path = dir + "/lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(msg("cannot open the cache lock ", path, ": ", std::strerror(errno)));
  const int op = mode == Mode::exclusive ? LOCK_EX : LOCK_SH;
  if (::flock(fd_, op | LOCK_NB) != 0) {
    const int err = errno;
    if (err != EWOULDBLOCK) {
      ::close(fd_);
      throw InputError(msg("cannot lock the cache ", dir, ": ", std::strerror(err)));
    }
    const std::string holder = holder_of(fd_);
    if (!wait) {
      ::close(fd_);
      throw InputError(msg("the cache ", dir, " is in use by ", holder,
                           "; wait for it to finish, pass --wait to queue behind it, or use "
                           "another --cache directory"));
    }
    std::fprintf(stderr, "grainsweep: the cache %s is in use by %s; waiting for it...\n",
                 dir.c_str(), holder.c_str());
    while (::flock(fd_, op) != 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd_);
      throw InputError(msg("cannot lock the cache ", dir, ": ", std::strerror(e)));
    }
  }
  if (mode == Mode::exclusive) {
    const std::string who = msg("grainsweep ", command, " (pid ", ::getpid(), ")\n");
    if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, who.data(), who.size(), 0);
  }
}

CacheLock::~CacheLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace gs::pipeline
