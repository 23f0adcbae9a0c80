#include "io/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace gs::io {

namespace {

/// Forces the file's data to disk, so that the rename cannot become visible before the content
/// (file systems may reorder the two after a crash otherwise).
void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(
        msg(path, ": cannot reopen the written file to sync it: ", std::strerror(errno)));
  const int status = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (status != 0)
    throw InputError(msg(path, ": cannot flush the file to disk: ", std::strerror(error)));
}

void sync_directory_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the rename itself has succeeded
  (void)::fsync(fd);
  ::close(fd);
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
}

}  // namespace

std::string temporary_path(const std::string& path) {
  return path + ".tmp";
}

void write_atomically(const std::vector<AtomicOutput>& outputs) {
  std::vector<std::string> temporaries;
  try {
    for (const AtomicOutput& out : outputs) {
      temporaries.push_back(temporary_path(out.path));
      out.write(temporaries.back());
      sync_to_disk(temporaries.back());
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      if (std::rename(temporaries[k].c_str(), outputs[k].path.c_str()) != 0)
        throw InputError(msg(outputs[k].path, ": cannot move the finished file ", temporaries[k],
                             " into place: ", std::strerror(errno)));
      temporaries[k].clear();
    }
  } catch (...) {
    for (const std::string& t : temporaries)
      if (!t.empty()) remove_quietly(t);
    throw;
  }
  if (!outputs.empty()) sync_directory_of(outputs.front().path);
}

void commit_file(const std::string& temporary, const std::string& path) {
  sync_to_disk(temporary);
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw InputError(msg(path, ": cannot move the finished file ", temporary,
                         " into place: ", std::strerror(errno)));
  sync_directory_of(path);
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary)>& write) {
  write_atomically(std::vector<AtomicOutput>{{path, write}});
}

void write_text_atomically(const std::string& path, std::string_view text) {
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(msg(temporary, ": cannot open for writing"));
    out.write(text.data(), std::streamsize(text.size()));
    if (!out.flush()) throw InputError(msg(temporary, ": write failed"));
  });
}

}  // namespace gs::io
