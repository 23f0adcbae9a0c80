#include "pipeline/report/gc.hpp"

#include <filesystem>
#include <set>

namespace gs::pipeline {

namespace fs = std::filesystem;

namespace {

std::uintmax_t tree_bytes(const std::string& dir) {
  std::uintmax_t bytes = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->is_regular_file(ec)) bytes += it->file_size(ec);
  return bytes;
}

}  // namespace

GcReport collect_garbage(CacheStore& store, const std::vector<Campaign>& keep, bool dry_run) {
  std::set<std::string> referenced;
  for (const Campaign& c : keep)
    for (const NodeSpec& n : c.nodes) referenced.insert(n.key);
  GcReport r;
  for (const std::string& key : store.entry_keys()) {
    if (referenced.count(key)) {
      ++r.entries_kept;
      continue;
    }
    ++r.entries_removed;
    r.bytes_freed += tree_bytes(store.entry_dir(key));
    if (!dry_run) {
      store.remove_entry(key);
      store.remove_lock_file(key);
    }
  }
  for (const std::string& key : store.partial_keys()) {
    if (referenced.count(key)) continue;
    ++r.partials_removed;
    r.bytes_freed += tree_bytes(store.partial_dir(key));
    if (!dry_run) {
      store.remove_partial(key);
      store.remove_lock_file(key);
    }
  }
  if (!dry_run) store.clean_tmp();
  return r;
}

}  // namespace gs::pipeline
