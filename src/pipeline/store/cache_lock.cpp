#include "pipeline/store/cache_lock.hpp"

#include <cstdio>

#include "core/error.hpp"

namespace gs::pipeline {

CacheLock::CacheLock(const std::string& dir, Mode mode, bool wait, const std::string& command)
    : lock_(dir + "/lock", mode == Mode::shared) {
  if (lock_.try_lock(mode)) {
    if (mode == Mode::exclusive) lock_.write_holder(describe_this_process(command));
    return;
  }
  // Only an exclusive holder (gc) writes its name; shared holders are many and anonymous.
  const std::string holder =
      mode == Mode::shared ? lock_.holder() : "other grainsweep processes (run, node or export)";
  if (!wait)
    throw InputError(msg("the cache ", dir, " is in use by ", holder,
                         "; wait for it to finish, pass --wait to queue behind it, or use "
                         "another --cache directory"));
  std::fprintf(stderr, "grainsweep: the cache %s is in use by %s; waiting for it...\n", dir.c_str(),
               holder.c_str());
  lock_.lock(mode);
  if (mode == Mode::exclusive) lock_.write_holder(describe_this_process(command));
}

}  // namespace gs::pipeline
