#pragma once
// The cache owns only what it created. A cache directory carries a marker,
// DIR/grainsweep-cache.json ({"format": "grainsweep-cache", "format_version": 1, ...}), written
// when the directory is made a cache (it must then be new or empty). A command that writes or
// removes anything (run, node, gc) or reads (status, export) first checks the directory:
//   - '' , the filesystem root, the home directory and its parents, and system folders (/usr,
//     /etc, /tmp, ...) are refused outright;
//   - an existing directory without the marker is refused unless it is empty (then it becomes a
//     cache) or holds nothing but a cache's own folders (a cache made before the marker existed,
//     adopted by writing the marker);
//   - a new cache inside another cache is refused;
//   - the cache's own folders (entries, partial, tmp, locks, slurm) must be real directories,
//     not symbolic links to elsewhere.
// Symbolic links on the way to DIR are resolved first, so the checks apply to the real place.

#include <functional>
#include <string>

namespace gs::pipeline {

inline constexpr const char* kCacheMarkerFile = "grainsweep-cache.json";
inline constexpr int kCacheFormatVersion = 1;

enum class CacheAccess {
  read,   ///< status, export: an absent directory is fine (nothing is cached)
  write,  ///< run, node, gc: an absent or empty directory is made a cache
};

/// The folders a cache owns below its root.
inline constexpr const char* kCacheFolders[] = {"entries", "partial", "tmp", "locks", "slurm"};

/// Checks `dir` for `access` as described above and, for `write`, creates the layout and the
/// marker. `note` receives a sentence when an old cache is adopted. Throws gs::InputError naming
/// the option `--cache`, the directory and what to do instead.
void prepare_cache_directory(const std::string& dir, CacheAccess access,
                             const std::function<void(const std::string&)>& note);

/// True when `dir` carries the marker.
bool is_marked_cache(const std::string& dir);

}  // namespace gs::pipeline
