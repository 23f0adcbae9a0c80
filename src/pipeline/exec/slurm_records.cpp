#include "pipeline/exec/slurm_records.hpp"

#include <chrono>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_write.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

Json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return Json::parse(in);
  } catch (const Json::exception&) {
    return nullptr;  // being replaced, or damaged: treated as absent
  }
}

std::string node_record(const CacheStore& store, const std::string& key) {
  return slurm_dir(store) + "/nodes/" + key + ".json";
}

}  // namespace

std::string slurm_job_name(const std::string& key) {
  return "gs-" + key.substr(0, 16);
}

std::string slurm_dir(const CacheStore& store) {
  return store.root() + "/slurm";
}

void write_text_atomically(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  io::write_text_atomically(path, text);
}

std::vector<SubmittedJob> read_submitted_jobs(const CacheStore& store, const std::string& key) {
  std::vector<SubmittedJob> jobs;
  const Json j = read_json(node_record(store, key));
  if (!j.is_object() || !j.contains("jobs") || !j["jobs"].is_array()) return jobs;
  for (const Json& e : j["jobs"])
    if (e.is_object() && e.contains("id") && e["id"].is_string())
      jobs.push_back({e["id"].get<std::string>(), e.value("submitted", 0.0)});
  return jobs;
}

void record_submitted_job(const CacheStore& store, const std::string& key, const std::string& label,
                          const SubmittedJob& job) {
  Json jobs = Json::array();
  for (const SubmittedJob& j : read_submitted_jobs(store, key))
    jobs.push_back({{"id", j.id}, {"submitted", j.submitted}});
  jobs.push_back({{"id", job.id}, {"submitted", job.submitted}});
  const Json record = {{"key", key}, {"label", label}, {"jobs", jobs}};
  write_text_atomically(node_record(store, key), record.dump(2) + "\n");
}

namespace {

std::optional<JobExit> read_exit_file(const std::string& path, const std::string& id) {
  const Json j = read_json(path);
  if (!j.is_object() || !j.contains("exit")) return std::nullopt;
  try {
    JobExit e;
    e.job = j.value("job", id);
    e.key = j.value("key", "");
    e.host = j.value("host", "");
    e.exit = j.at("exit").get<int>();
    e.start = j.value("start", 0.0);
    e.end = j.value("end", 0.0);
    e.restart = j.value("restart", 0);
    e.requeued = j.value("requeued", false);
    return e;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<JobExit> read_job_exit(const CacheStore& store, const std::string& id) {
  return read_exit_file(slurm_dir(store) + "/exits/" + id + ".json", id);
}

std::vector<JobExit> read_job_runs(const CacheStore& store, const std::string& id) {
  std::vector<JobExit> runs;
  for (int r = 0;; ++r) {
    auto e = read_exit_file(msg(slurm_dir(store), "/exits/", id, ".r", r, ".json"), id);
    if (!e) break;
    runs.push_back(*e);
  }
  return runs;
}

std::string job_log(const CacheStore& store, const std::string& key, const std::string& id,
                    const char* stream) {
  return msg(slurm_dir(store), "/logs/", slurm_job_name(key), ".", id, ".", stream);
}

std::string file_tail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    last.push_back(line);
    if (int(last.size()) > lines) last.pop_front();
  }
  std::string out;
  for (const std::string& l : last) out += l + "\n";
  return out;
}

}  // namespace gs::pipeline
