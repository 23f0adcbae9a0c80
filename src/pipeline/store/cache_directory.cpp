#include "pipeline/store/cache_directory.hpp"

#include <pwd.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_write.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;

namespace {

fs::path real_place(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) throw InputError(msg("--cache ", dir, ": cannot resolve the path (", ec.message(), ")"));
  return p;
}

fs::path canonical_or_empty(const char* path) {
  if (!path || !*path) return {};
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::path() : p;
}

/// Places no cache may take: the root, home and its parents, system folders.
std::string forbidden_reason(const fs::path& p) {
  if (p == p.root_path()) return "the filesystem root";
  std::vector<fs::path> homes = {canonical_or_empty(std::getenv("HOME"))};
  if (const passwd* pw = ::getpwuid(::getuid())) homes.push_back(canonical_or_empty(pw->pw_dir));
  for (const fs::path& home : homes) {
    if (home.empty()) continue;
    if (p == home) return "the home directory";
    for (fs::path up = home.parent_path(); up != up.root_path(); up = up.parent_path())
      if (p == up) return "a parent of the home directory";
  }
  static const char* kSystem[] = {
      "/bin",     "/boot",    "/dev",       "/dev/shm", "/etc",     "/home",   "/lib",
      "/lib32",   "/lib64",   "/libx32",    "/media",   "/mnt",     "/opt",    "/proc",
      "/root",    "/run",     "/sbin",      "/srv",     "/sys",     "/tmp",    "/usr",
      "/usr/bin", "/usr/lib", "/usr/local", "/var",     "/var/lib", "/var/tmp"};
  for (const char* s : kSystem)
    if (p == canonical_or_empty(s)) return "a system folder";
  std::error_code ec;
  const fs::path tmp = fs::temp_directory_path(ec);
  if (!ec && p == canonical_or_empty(tmp.c_str())) return "the system's temporary folder";
  return "";
}

bool only_cache_folders(const fs::path& p) {
  static const std::set<std::string> kOld = {"entries", "partial", "tmp", "lock"};
  bool has_entries = false;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p, ec)) {
    const std::string name = e.path().filename().string();
    if (!kOld.count(name)) return false;
    if (name == "entries") has_entries = e.is_directory() && !e.is_symlink();
  }
  return !ec && has_entries;
}

void write_marker(const fs::path& p) {
  const nlohmann::json marker = {{"format", "grainsweep-cache"},
                                 {"format_version", kCacheFormatVersion},
                                 {"about",
                                  "a grainsweep cache: grainsweep writes and removes files "
                                  "only in directories that carry this file"}};
  io::write_text_atomically((p / kCacheMarkerFile).string(), marker.dump(2) + '\n');
}

void check_marker(const std::string& dir, const fs::path& p) {
  std::ifstream in(p / kCacheMarkerFile);
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(msg("--cache ", dir, ": ", (p / kCacheMarkerFile).string(),
                         " does not parse (", e.what(), "); is this a grainsweep cache?"));
  }
  if (!m.is_object() || m.value("format", "") != "grainsweep-cache")
    throw InputError(msg("--cache ", dir, ": ", (p / kCacheMarkerFile).string(),
                         " does not describe a grainsweep cache"));
  const int version = m.value("format_version", 0);
  if (version > kCacheFormatVersion)
    throw InputError(msg("--cache ", dir, ": the cache has format version ", version,
                         ", this grainsweep reads up to ", kCacheFormatVersion,
                         " (use a newer grainsweep)"));
}

/// The nearest ancestor of `p` (not `p` itself) that is a cache, or empty.
fs::path enclosing_cache(const fs::path& p) {
  for (fs::path up = p.parent_path();; up = up.parent_path()) {
    if (is_marked_cache(up.string())) return up;
    if (up == up.root_path()) return {};
  }
}

void check_own_folders(const std::string& dir, const fs::path& p) {
  for (const char* sub : kCacheFolders) {
    std::error_code ec;
    const fs::file_status s = fs::symlink_status(p / sub, ec);
    if (ec || !fs::exists(s)) continue;
    if (fs::is_symlink(s))
      throw InputError(msg("--cache ", dir, ": ", (p / sub).string(),
                           " is a symbolic link; a cache keeps its files in its own folders and "
                           "never follows a link out of them (remove the link)"));
    if (!fs::is_directory(s))
      throw InputError(msg("--cache ", dir, ": ", (p / sub).string(),
                           " is not a directory; this is not a well-formed grainsweep cache"));
  }
}

}  // namespace

bool is_marked_cache(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kCacheMarkerFile, ec);
}

void prepare_cache_directory(const std::string& dir, CacheAccess access,
                             const std::function<void(const std::string&)>& note) {
  if (dir.empty())
    throw InputError(
        "--cache is empty; give the cache a directory of its own, e.g. --cache grainsweep-cache");
  const fs::path p = real_place(dir);
  const std::string shown = p.string() == dir ? dir : msg(dir, " (", p.string(), ")");
  if (const std::string why = forbidden_reason(p); !why.empty())
    throw InputError(msg("--cache ", shown, " is ", why,
                         ", not a place for a cache; give the cache a directory of its own, "
                         "e.g. --cache grainsweep-cache"));
  std::error_code ec;
  const bool exists = fs::exists(p, ec);
  if (exists && !fs::is_directory(p, ec))
    throw InputError(msg("--cache ", shown, " is a file, not a directory"));
  const bool marked = exists && is_marked_cache(p.string());
  if (marked) {
    check_marker(dir, p);
  } else if (exists && !fs::is_empty(p, ec)) {
    if (!only_cache_folders(p))
      throw InputError(msg("--cache ", shown, " is not empty and has no ", kCacheMarkerFile,
                           ", so it is not a grainsweep cache; grainsweep writes and removes "
                           "files only in a cache it created: give a new or empty directory"));
    if (access == CacheAccess::write) {
      write_marker(p);
      if (note)
        note(msg("adopted the cache ", shown, " (made before caches carried ", kCacheMarkerFile,
                 "): marker written"));
    }
  } else if (access == CacheAccess::write) {
    if (const fs::path outer = enclosing_cache(p); !outer.empty())
      throw InputError(msg("--cache ", shown, " is inside the cache ", outer.string(),
                           "; a cache inside another cache could be taken for its files: give "
                           "a directory outside it"));
    fs::create_directories(p);
    write_marker(p);
  }
  if (!fs::exists(p, ec)) return;  // read access to a cache not made yet: nothing is cached
  check_own_folders(dir, p);
  if (access == CacheAccess::write)
    for (const char* sub : kCacheFolders) fs::create_directories(p / sub);
}

}  // namespace gs::pipeline
