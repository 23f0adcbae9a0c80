#include "cli/run_command.hpp"

#include <cstdio>
#include <cstdlib>

#ifdef GS_WITH_PIPELINE

#include <csignal>
#include <memory>

#include "cli/slurm_options.hpp"
#include "pipeline/campaign_run.hpp"
#include "pipeline/exec/console_observer.hpp"

namespace gs::cli {

namespace {

std::atomic<bool> g_interrupt{false};

extern "C" void on_sigint(int) {
  // First Ctrl-C: stop at the next step boundary after a checkpoint. Second: default action.
  g_interrupt.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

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

int run(const RunOptionsCli& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  std::printf("grainsweep run: campaign %s from %s, %zu nodes, cache %s\n", w.workflow.name.c_str(),
              w.source.c_str(), w.campaign.nodes.size(), o.cache.c_str());
  std::fflush(stdout);
  pipeline::RunOptions options;
  options.threads = o.threads;
  options.stepper_threads = o.stepper_threads;
  options.interrupt = &g_interrupt;
  std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  pipeline::ConsoleObserver observer(stdout, o.interval, o.quiet);
  pipeline::RunReport report;
  if (o.executor.executor == "slurm") {
    pipeline::SlurmRunOptions slurm = slurm_run_options(o.executor, o.workflow);
    slurm.interrupt = &g_interrupt;
    report = pipeline::run_campaign_on_slurm(w, {o.cache, o.wait}, slurm, observer);
  } else {
    report = pipeline::run_campaign(w, {o.cache, o.wait}, options, observer);
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const bool interrupted = g_interrupt.load();
  if (interrupted)
    std::printf("\ninterrupted: rerun the same command to resume from the checkpoints%s\n",
                o.executor.executor == "slurm"
                    ? " (jobs still queued or running are left alone and picked up)"
                    : "");
  pipeline::print_run_summary(stdout, w.campaign, report);
  if (interrupted) return 130;
  return report.complete() ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a campaign (the embedded workflows/demo.json without WORKFLOW), reusing cached "
      "nodes and resuming checkpoints");
  cmd->add_option("workflow", opt->workflow, "Workflow JSON (docs/workflow-format.md)");
  cmd->add_option("--cache", opt->cache, "Cache directory")->capture_default_str();
  cmd->add_option("--threads,-j", opt->threads,
                  "Total threads: concurrent DEM nodes x stepper threads never exceeds it "
                  "(default: all cores)");
  cmd->add_option("--stepper-threads", opt->stepper_threads,
                  "Threads per DEM stepper (default 1: run independent DEM nodes side by side)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--wait", opt->wait, "Wait while gc holds the cache (other runs share it)");
  cmd->add_flag("--quiet,-q", opt->quiet, "Print only failures and the summary");
  cmd->add_option("--progress-interval", opt->interval, "Seconds between progress lines")
      ->capture_default_str();
  add_executor_options(cmd, opt->executor);
  cmd->callback([opt] {
    const int code = run(*opt);
    std::fflush(stdout);
    if (code != 0) std::exit(code);
  });
}

}  // namespace gs::cli

#else

#include "cli/pipeline_unavailable.hpp"

namespace gs::cli {

void add_run_command(CLI::App& app) {
  add_unavailable_command(app, "run", "Run a campaign (not in this build)");
}

}  // namespace gs::cli

#endif
