#include "pipeline/exec/slurm_executor.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.hpp"
#include "pipeline/exec/console_observer.hpp"
#include "pipeline/exec/node_runner.hpp"
#include "pipeline/exec/slurm_job_script.hpp"
#include "pipeline/exec/slurm_records.hpp"
#include "pipeline/hash/sha256.hpp"
#include "pipeline/report/status.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/entry_lock.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kMaxFailures = 2;  // a node failing this often is reported, not resubmitted
constexpr int kMaxStalls = 2;    // stops in a row without a new checkpoint
constexpr int kStopped = 130, kStoppedByTerm = 143, kBusy = 75;
// How long a job squeue no longer lists as active may take to show its exit record (its
// epilog, or a shared filesystem's attribute cache).
constexpr double kRecordGraceSeconds = 60;
// A job just submitted may not be listed by squeue yet.
constexpr double kListingGraceSeconds = 60;

double epoch_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string join_ids(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ", ") + id;
  return s;
}

std::string indent(const std::string& text) {
  std::string out;
  std::size_t a = 0;
  while (a < text.size()) {
    const std::size_t b = text.find('\n', a);
    out += "\n    " + text.substr(a, b == std::string::npos ? std::string::npos : b - a);
    if (b == std::string::npos) break;
    a = b + 1;
  }
  return out;
}

enum class Phase { waiting, queued, done, failed, skipped };

struct Track {
  Phase phase = Phase::waiting;
  std::string job;  ///< the active job, if any
  std::vector<std::string> jobs;
  double submitted = 0;  ///< epoch seconds of the active job's submission
  double first_submitted = 0;
  double over_since = -1;
  std::string last_state;
  int failures = 0, stalls = 0, requeues = 0;
  int restart_seen = -1;
  int released_restart = -1;
  std::string progress_at_stop;  ///< progress.json when the last job started or stopped
  std::string progress_shown;
  bool busy_reported = false;
  bool ours = false;  ///< a job of this or an earlier coordinator produced the entry
};

class Coordinator {
 public:
  Coordinator(const Campaign& c, CacheStore& store, const SlurmRunOptions& opt, RunObserver& obs)
      : c_(c),
        store_(store),
        opt_(opt),
        obs_(obs),
        tracks_(c.nodes.size()),
        reports_(c.nodes.size()) {}

  RunReport go() {
    const auto t0 = Clock::now();
    prepare_files();
    for (std::size_t k = 0; k < c_.nodes.size(); ++k)
      if (cached(k)) {
        tracks_[k].phase = Phase::done;
        reports_[k].outcome = NodeOutcome::cached;
        obs_.finished(c_.nodes[k], reports_[k]);
      }
    std::string error;
    auto first = client_.jobs(&error);
    if (!first)
      throw InputError(msg("squeue does not answer (", error,
                           "); is this a Slurm cluster's login node, with SLURM_CONF set?"));
    adopt(*first);
    while (!all_final()) {
      if (interrupted()) break;
      auto jobs = client_.jobs(&error);
      if (!jobs) {
        obs_.warning(msg("squeue failed (", error, "); trying again"));
        sleep_poll();
        continue;
      }
      changed_ = false;
      for (std::size_t k = 0; k < c_.nodes.size() && !interrupted(); ++k) advance(k, *jobs);
      if (!changed_ && !all_final()) sleep_poll();
    }
    RunReport report;
    for (std::size_t k = 0; k < c_.nodes.size(); ++k) {
      const Track& t = tracks_[k];
      if (!t.jobs.empty()) reports_[k].note = job_note(t);
      if (!t.job.empty()) reports_[k].note += msg(" -- job ", t.job, " still queued or running");
    }
    report.nodes = reports_;
    report.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    report.executor =
        msg("Slurm: ", submitted_, " job(s) submitted by this coordinator",
            opt_.slurm.max_jobs > 0 ? msg(", at most ", opt_.slurm.max_jobs, " at once")
                                    : std::string());
    return report;
  }

 private:
  bool interrupted() const { return opt_.interrupt && opt_.interrupt->load(); }

  /// "jobs 11, 13: 2 runs, 9.0s in jobs, 14.2s from submission to end (5.2s waiting)".
  std::string job_note(const Track& t) const {
    int runs = 0;
    double in_jobs = 0, last_end = 0;
    for (const std::string& id : t.jobs)
      for (const JobExit& e : read_job_runs(store_, id)) {
        ++runs;
        in_jobs += e.end - e.start;
        last_end = std::max(last_end, e.end);
      }
    std::string note = msg(t.jobs.size() > 1 ? "jobs " : "job ", join_ids(t.jobs));
    if (runs > 0) {
      note +=
          msg(": ", runs, runs > 1 ? " runs, " : " run, ", format_duration(in_jobs), " in jobs");
      if (t.first_submitted > 0 && last_end >= t.first_submitted) {
        const double total = last_end - t.first_submitted;
        note += msg(", ", format_duration(total), " from submission to end (",
                    format_duration(std::max(0.0, total - in_jobs)), " waiting)");
      }
    }
    return note;
  }

  bool cached(std::size_t k) const {
    return store_.check(c_.nodes[k].key).state == CacheStore::State::valid;
  }

  /// Nodes without DEM steps run in the coordinator.
  bool cheap(std::size_t k) const { return c_.nodes[k].estimated_steps == 0; }

  bool all_final() const {
    for (const Track& t : tracks_)
      if (t.phase == Phase::waiting || t.phase == Phase::queued) return false;
    return true;
  }

  int active_jobs() const {
    int n = 0;
    for (const Track& t : tracks_) n += !t.job.empty();
    return n;
  }

  void sleep_poll() const {
    const auto until = Clock::now() + std::chrono::duration<double>(opt_.slurm.poll_seconds);
    while (Clock::now() < until && !interrupted())
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  void prepare_files() {
    const std::string dir = slurm_dir(store_);
    script_ = dir + "/node-job.sh";
    write_text_atomically(script_, node_job_script());
    ::chmod(script_.c_str(), 0755);
    workflow_copy_ = msg(dir, "/workflows/", sha256_hex(opt_.workflow_text).substr(0, 16), "/",
                         opt_.workflow_name, ".json");
    if (!fs::exists(workflow_copy_)) write_text_atomically(workflow_copy_, opt_.workflow_text);
    fs::create_directories(dir + "/logs");
    fs::create_directories(dir + "/exits");
  }

  std::string progress_text(std::size_t k) const {
    const nlohmann::json p = read_progress(store_, c_.nodes[k].key);
    return p.is_null() ? std::string() : p.dump();
  }

  /// Jobs an earlier coordinator submitted that are still queued or running are left to run.
  void adopt(const std::map<std::string, SlurmJobState>& jobs) {
    std::map<std::string, std::string> by_name;  // job name -> an active id
    for (const auto& [id, j] : jobs)
      if (j.active()) by_name[j.name] = id;
    for (std::size_t k = 0; k < c_.nodes.size(); ++k) {
      Track& t = tracks_[k];
      if (t.phase == Phase::done) continue;
      const std::string& key = c_.nodes[k].key;
      std::string active;
      double submitted = epoch_now();
      for (const SubmittedJob& s : read_submitted_jobs(store_, key)) {
        t.jobs.push_back(s.id);
        if (auto it = jobs.find(s.id); it != jobs.end() && it->second.active()) {
          active = s.id;
          submitted = s.submitted;
        }
      }
      if (active.empty())
        if (auto it = by_name.find(slurm_job_name(key)); it != by_name.end()) {
          active = it->second;
          if (std::find(t.jobs.begin(), t.jobs.end(), active) == t.jobs.end())
            t.jobs.push_back(active);
        }
      if (active.empty()) {
        t.jobs.clear();  // history of an earlier coordinator: nothing of it is running
        continue;
      }
      t.job = active;
      t.jobs = {active};
      t.submitted = t.first_submitted = submitted;
      t.phase = Phase::queued;
      t.progress_at_stop = progress_text(k);
      if (auto e = read_job_exit(store_, active)) t.restart_seen = e->restart;
      obs_.event(
          c_.nodes[k], "adopt",
          msg("job ", active, " (", jobs.at(active).state, "), submitted earlier, is left to run"));
    }
  }

  void finish(std::size_t k, Phase phase, NodeOutcome outcome) {
    tracks_[k].phase = phase;
    reports_[k].outcome = outcome;
    obs_.finished(c_.nodes[k], reports_[k]);
    changed_ = true;
  }

  void finish_from_entry(std::size_t k) {
    NodeReport& r = reports_[k];
    try {
      const nlohmann::json m = store_.manifest(c_.nodes[k].key);
      r.wall_seconds = m.value("wall_seconds", 0.0);
      r.steps = m.value("dem_steps", std::int64_t(0));
      r.resumed = m.value("resumed", false);
    } catch (const std::exception&) {
    }
    Track& t = tracks_[k];
    t.job.clear();
    finish(k, Phase::done, t.ours || !t.jobs.empty() ? NodeOutcome::ran : NodeOutcome::cached);
  }

  /// A job stopped at a checkpoint; true when the node is stuck (it is then reported failed).
  bool stalled(std::size_t k, const std::string& why) {
    Track& t = tracks_[k];
    const std::string now = progress_text(k);
    t.stalls = now == t.progress_at_stop ? t.stalls + 1 : 0;
    t.progress_at_stop = now;
    if (t.stalls < kMaxStalls) return false;
    reports_[k].error = msg(why, ", ", t.stalls,
                            " times in a row without a new checkpoint: its time limit (--time) "
                            "is shorter than one checkpoint interval (for a sweep, one "
                            "frequency step); give a longer --time");
    if (!t.job.empty()) client_.cancel(t.job);
    t.job.clear();
    obs_.event(c_.nodes[k], "FAILED", reports_[k].error);
    finish(k, Phase::failed, NodeOutcome::failed);
    return true;
  }

  void advance(std::size_t k, const std::map<std::string, SlurmJobState>& jobs) {
    Track& t = tracks_[k];
    const NodeSpec& node = c_.nodes[k];
    if (t.phase != Phase::waiting && t.phase != Phase::queued) return;
    for (std::size_t in : node.inputs) {
      const Phase p = tracks_[in].phase;
      if (p == Phase::failed || p == Phase::skipped) {
        finish(k, Phase::skipped, NodeOutcome::skipped);
        return;
      }
      if (p != Phase::done) return;
    }
    if (!t.job.empty() && !watch_job(k, jobs)) return;
    if (t.phase != Phase::waiting) return;
    if (cheap(k)) {
      run_here(k);
      return;
    }
    std::string holder;
    if (entry_busy(store_.root(), node.key, &holder)) {
      if (!t.busy_reported)
        obs_.event(node, "busy", msg("being computed by ", holder, "; waiting"));
      t.busy_reported = true;
      return;
    }
    t.busy_reported = false;
    if (cached(k)) {  // finished by whoever held it
      finish_from_entry(k);
      return;
    }
    if (opt_.slurm.max_jobs > 0 && active_jobs() >= opt_.slurm.max_jobs) return;
    submit(k);
  }

  /// Follows the node's active job; true when it is over and the node needs another one.
  bool watch_job(std::size_t k, const std::map<std::string, SlurmJobState>& jobs) {
    Track& t = tracks_[k];
    const NodeSpec& node = c_.nodes[k];
    const auto listed = jobs.find(t.job);
    const std::optional<JobExit> exit = read_job_exit(store_, t.job);
    const bool active = listed != jobs.end() ? listed->second.active()
                                             : epoch_now() - t.submitted < kListingGraceSeconds;
    if (active) {
      if (exit && exit->requeued && exit->restart > t.restart_seen) {
        t.restart_seen = exit->restart;
        ++t.requeues;
        obs_.event(node, "requeue",
                   msg("job ", t.job,
                       " stopped at its checkpoint before its time limit and "
                       "requeued itself"));
        if (stalled(k, msg("job ", t.job, " was requeued"))) return false;
      }
      if (listed != jobs.end()) {
        const SlurmJobState& j = listed->second;
        // A requeued job waits about two minutes (its begin time); it may start at once.
        if (j.state == "PENDING" && j.reason == "BeginTime" && exit && exit->requeued &&
            t.released_restart < exit->restart) {
          t.released_restart = exit->restart;
          client_.start_now(t.job);
        }
        if (j.state != t.last_state) {
          if (j.state == "RUNNING") obs_.event(node, "run", msg("job ", t.job, " is running"));
          t.last_state = j.state;
        }
      }
      const std::string progress = progress_text(k);
      if (!progress.empty() && progress != t.progress_shown) {
        t.progress_shown = progress;
        obs_.event(node, "ckpt",
                   msg("job ", t.job, ": ",
                       describe_progress(nlohmann::json::parse(progress, nullptr, false))));
      }
      return false;
    }
    if (cached(k)) {
      finish_from_entry(k);
      return false;
    }
    const std::string state = listed != jobs.end() ? listed->second.state : "no longer listed";
    if (!exit) {
      if (t.over_since < 0) t.over_since = epoch_now();
      if (epoch_now() - t.over_since < kRecordGraceSeconds) return false;
    }
    const std::string job = t.job;
    t.job.clear();
    t.over_since = -1;
    t.phase = Phase::waiting;
    changed_ = true;
    const int rc = exit ? exit->exit : -1;
    static const char* kStops[] = {"CANCELLED", "TIMEOUT", "PREEMPTED", "NODE_FAIL", "BOOT_FAIL"};
    const bool stop_state =
        std::find(std::begin(kStops), std::end(kStops), state) != std::end(kStops);
    if (rc == kStopped || rc == kStoppedByTerm || (!exit && stop_state)) {
      const std::string why =
          msg("job ", job, " stopped (", state, exit ? "" : ", no exit record", ")");
      if (stalled(k, why)) return false;
      obs_.event(node, "stopped", why + (exit ? " at its checkpoint" : "") + "; resubmitting");
      return true;
    }
    if (rc == kBusy) {
      obs_.event(node, "busy", msg("job ", job, " found it being computed elsewhere; waiting"));
      return true;
    }
    ++t.failures;
    std::string tail = file_tail(job_log(store_, node.key, job, "err"), 12);
    if (tail.empty()) tail = file_tail(job_log(store_, node.key, job, "out"), 12);
    const std::string what = exit ? msg("job ", job, " exited with ", rc)
                                  : msg("job ", job, " ended (", state, ") without an exit record");
    reports_[k].error = what;
    obs_.event(node, "FAILED",
               msg(what, " (failure ", t.failures, " of ", kMaxFailures,
                   "); its stderr ends:", tail.empty() ? std::string(" (empty)") : indent(tail)));
    if (t.failures >= kMaxFailures) {
      reports_[k].error =
          msg("failed ", t.failures == 2 ? std::string("twice") : msg(t.failures, " times"),
              " (jobs ", join_ids(t.jobs), "), not resubmitted; last: ", what, "; logs in ",
              slurm_dir(store_), "/logs");
      finish(k, Phase::failed, NodeOutcome::failed);
      return false;
    }
    return true;
  }

  void submit(std::size_t k) {
    Track& t = tracks_[k];
    const NodeSpec& node = c_.nodes[k];
    const SlurmSettings& s = opt_.slurm;
    const std::string logs = slurm_dir(store_) + "/logs/%x.%j.";
    const long limit = s.time_limit.empty() ? 0 : parse_slurm_time(s.time_limit);
    std::vector<std::string> args = {"--job-name=" + slurm_job_name(node.key),
                                     "--output=" + logs + "out",
                                     "--error=" + logs + "err",
                                     "--open-mode=append",
                                     "--requeue",
                                     msg("--signal=B:USR1@", limit ? warning_margin(limit) : 300),
                                     msg("--cpus-per-task=", s.cpus_per_task)};
    if (!s.partition.empty()) args.push_back("--partition=" + s.partition);
    if (!s.time_limit.empty()) args.push_back("--time=" + s.time_limit);
    args.insert(args.end(), s.extra.begin(), s.extra.end());
    args.insert(args.end(), {script_, opt_.grainsweep_binary, workflow_copy_, node.key,
                             store_.root(), std::to_string(s.cpus_per_task)});
    std::string id;
    try {
      id = client_.submit(args);
    } catch (const InputError& e) {
      if (submitted_ == 0) throw;  // the very first submission: a setup problem, not the node's
      ++t.failures;
      reports_[k].error = e.what();
      obs_.event(node, "FAILED", msg("cannot submit: ", e.what()));
      if (t.failures >= kMaxFailures) finish(k, Phase::failed, NodeOutcome::failed);
      return;
    }
    ++submitted_;
    const bool again = !t.jobs.empty();
    t.job = id;
    t.jobs.push_back(id);
    t.submitted = epoch_now();
    if (t.first_submitted == 0) t.first_submitted = t.submitted;
    t.last_state.clear();
    t.restart_seen = -1;
    t.released_restart = -1;
    t.ours = true;
    if (!again) t.progress_at_stop = progress_text(k);
    t.phase = Phase::queued;
    changed_ = true;
    record_submitted_job(store_, node.key, node.label, {id, t.submitted});
    obs_.event(node, again ? "resub" : "submit",
               msg("job ", id, again ? " (resubmitted)" : "", ", est. ",
                   format_count(node.estimated_steps), " DEM steps of ", format_count(node.beads),
                   " beads"));
  }

  void run_here(std::size_t k) {
    ComputeOptions o;
    o.threads = 1;
    o.interrupt = opt_.interrupt;
    o.wait_for_lock = false;
    o.command = "run --executor slurm";
    NodeReport r = compute_node(c_, k, store_, o, obs_);
    changed_ = true;
    if (r.outcome == NodeOutcome::busy) {
      if (!tracks_[k].busy_reported) obs_.event(c_.nodes[k], "busy", r.error + "; waiting");
      tracks_[k].busy_reported = true;
      return;
    }
    if (r.outcome == NodeOutcome::interrupted) return;
    reports_[k] = r;
    if (r.outcome == NodeOutcome::ran || r.outcome == NodeOutcome::cached)
      finish(k, Phase::done, r.outcome);
    else
      finish(k, Phase::failed, NodeOutcome::failed);
  }

  const Campaign& c_;
  CacheStore& store_;
  const SlurmRunOptions& opt_;
  RunObserver& obs_;
  SlurmClient client_;
  std::vector<Track> tracks_;
  std::vector<NodeReport> reports_;
  std::string script_, workflow_copy_;
  int submitted_ = 0;
  bool changed_ = false;
};

}  // namespace

RunReport execute_on_slurm(const Campaign& campaign, CacheStore& store,
                           const SlurmRunOptions& options, RunObserver& observer) {
  if (!options.slurm.time_limit.empty()) parse_slurm_time(options.slurm.time_limit);
  FileLock coordinator(store.root() + "/slurm/coordinator.lock", false);
  if (!coordinator.try_lock(FileLock::Mode::exclusive))
    throw InputError(msg("another Slurm coordinator, ", coordinator.holder(),
                         ", is running with the cache ", store.root(),
                         "; let it finish or stop it first"));
  coordinator.write_holder(describe_this_process("run --executor slurm"));
  return Coordinator(campaign, store, options, observer).go();
}

}  // namespace gs::pipeline
