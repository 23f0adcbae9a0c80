#include "cli/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>

#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/slurm_options.hpp"
#include "cli/stop_signals.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"
#include "pipeline/campaign_run.hpp"
#include "pipeline/exec/console_observer.hpp"
#include "pipeline/workflow/parse_workflow.hpp"

namespace gs::cli {

namespace {

struct RunOptionsCli {
  std::string workflow;
  std::string cache = "grainsweep-cache";
  int threads = 0;
  int stepper_threads = 1;
  bool wait = false;
  bool quiet = false;
  double interval = 5.0;
  ExecutorChoice executor;
};

/// Forwards to the console and remembers which nodes are running, and since when they last
/// reported, to say what a slow stop is waiting for.
class RunningNodes : public pipeline::RunObserver {
 public:
  explicit RunningNodes(pipeline::RunObserver& next) : next_(next) {}
  void started(const pipeline::NodeSpec& node, bool dem) override {
    {
      std::lock_guard<std::mutex> guard(mutex_);
      last_report_[node.label] = Clock::now();
      any_started_ = true;
    }
    next_.started(node, dem);
  }
  void progress(const pipeline::NodeSpec& node, const pipeline::NodeProgress& p) override {
    {
      std::lock_guard<std::mutex> guard(mutex_);
      last_report_[node.label] = Clock::now();
    }
    next_.progress(node, p);
  }
  void finished(const pipeline::NodeSpec& node, const pipeline::NodeReport& r) override {
    {
      std::lock_guard<std::mutex> guard(mutex_);
      last_report_.erase(node.label);
    }
    next_.finished(node, r);
  }
  void warning(const std::string& text) override { next_.warning(text); }
  void event(const pipeline::NodeSpec& node, const std::string& tag,
             const std::string& text) override {
    next_.event(node, tag, text);
  }

  std::string describe() {
    std::lock_guard<std::mutex> guard(mutex_);
    if (last_report_.empty())
      return any_started_ ? "every node has stopped; the run is writing its summary"
                          : "no node has started yet (the run may be waiting for the cache "
                            "lock or reading the cache)";
    std::string text = "waiting for " + std::to_string(last_report_.size()) +
                       " running node(s) to reach a step boundary and write a checkpoint:";
    const auto now = Clock::now();
    for (const auto& [label, at] : last_report_)
      text += gs::msg(" ", label, " (last report ",
                      int(std::chrono::duration<double>(now - at).count()), " s ago)");
    return text;
  }

 private:
  using Clock = std::chrono::steady_clock;
  pipeline::RunObserver& next_;
  std::mutex mutex_;
  std::map<std::string, Clock::time_point> last_report_;
  bool any_started_ = false;
};

int run(const RunOptionsCli& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  std::printf("grainsweep run: campaign %s from %s, %zu nodes, cache %s\n", w.workflow.name.c_str(),
              w.source.c_str(), w.campaign.nodes.size(), o.cache.c_str());
  if (const std::string warning = pipeline::time_step_warning(w.workflow); !warning.empty())
    std::printf("warning: %s\n", warning.c_str());
  std::fflush(stdout);
  pipeline::ConsoleObserver console(stdout, o.interval, o.quiet);
  RunningNodes observer(console);
  pipeline::RunReport report;
  int signal_exit = 0;
  {
    // First SIGINT or SIGTERM: stop at the next step boundary after a checkpoint. Second: the
    // signal's default action.
    StopOnSignals stop([&observer] { return observer.describe(); });
    if (o.executor.executor == "slurm") {
      pipeline::SlurmRunOptions slurm = slurm_run_options(o.executor, o.workflow);
      slurm.interrupt = stop.flag();
      report = pipeline::run_campaign_on_slurm(w, {o.cache, o.wait}, slurm, observer);
    } else {
      pipeline::RunOptions options;
      options.threads = o.threads;
      options.stepper_threads = o.stepper_threads;
      options.interrupt = stop.flag();
      report = pipeline::run_campaign(w, {o.cache, o.wait}, options, observer);
    }
    signal_exit = stop.exit_code();
  }
  if (signal_exit != 0)
    std::printf("\ninterrupted: rerun the same command to resume from the checkpoints%s\n",
                o.executor.executor == "slurm"
                    ? " (jobs still queued or running are left alone and picked up)"
                    : "");
  pipeline::print_run_summary(stdout, w.campaign, report);
  if (signal_exit != 0) return signal_exit;
  return report.complete() ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto [cmd, opt] = add_subcommand<RunOptionsCli>(
      app, "run",
      "Run a campaign (the embedded workflows/demo.json without WORKFLOW), reusing cached "
      "nodes and resuming checkpoints");
  add_workflow_argument(cmd, opt->workflow, "Workflow JSON (docs/workflow-format.md)");
  add_cache_option(cmd, opt->cache);
  cmd->add_option("--threads,-j", opt->threads,
                  "Total threads: concurrent DEM nodes x stepper threads never exceeds it "
                  "(default: all cores)")
      ->check(thread_count());
  cmd->add_option("--stepper-threads", opt->stepper_threads,
                  "Threads per DEM stepper (default 1: run independent DEM nodes side by side)")
      ->check(thread_count());
  cmd->add_flag("--wait", opt->wait, "Wait while gc holds the cache (other runs share it)");
  cmd->add_flag("--quiet,-q", opt->quiet, "Print only failures and the summary");
  add_progress_interval_option(cmd, opt->interval);
  add_executor_options(cmd, opt->executor);
  exit_with(cmd, [opt] { return run(*opt); });
}

}  // namespace gs::cli
