#include "pipeline/store/entry_lock.hpp"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>

namespace gs::pipeline {

namespace {

std::mutex g_registry_mutex;
std::set<std::string> g_registry;  // lock files this process has open

}  // namespace

EntryLock::EntryLock(const std::string& cache_root, const std::string& key)
    : path_(cache_root + "/locks/" + key) {}

EntryLock::~EntryLock() {
  file_ = FileLock();  // unlocks and closes before the path leaves the registry
  if (registered_) {
    std::lock_guard<std::mutex> guard(g_registry_mutex);
    g_registry.erase(path_);
  }
}

bool EntryLock::enter_registry() {
  if (registered_) return true;
  std::lock_guard<std::mutex> guard(g_registry_mutex);
  registered_ = g_registry.insert(path_).second;
  held_in_this_process_ = !registered_;
  return registered_;
}

bool EntryLock::try_lock(const std::string& holder) {
  if (file_.locked()) return true;
  if (!enter_registry()) return false;
  if (file_.absent()) {
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path());
    file_ = FileLock(path_, false);
  }
  if (!file_.try_lock(FileLock::Mode::exclusive)) return false;
  if (!holder.empty()) file_.write_holder(holder);
  return true;
}

bool EntryLock::lock(const std::string& holder, const std::atomic<bool>* interrupt) {
  while (!try_lock(holder)) {
    if (interrupt && interrupt->load()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return true;
}

std::string EntryLock::holder() const {
  if (held_in_this_process_) return "this process";
  return file_.holder();
}

bool entry_busy(const std::string& cache_root, const std::string& key, std::string* holder) {
  EntryLock probe(cache_root, key);
  if (probe.try_lock("")) return false;
  if (holder) *holder = probe.holder();
  return true;
}

}  // namespace gs::pipeline
