#include "cli/node_command.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/subcommand.hpp"
#include "pipeline/exec/console_observer.hpp"
#include "pipeline/exec/node_runner.hpp"
#include "pipeline/store/cache_lock.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_node_stop_signal(int signal) {
  // Stop at the next boundary after a checkpoint. A second Ctrl-C kills; SIGTERM and SIGUSR1
  // (Slurm's cancel and time-limit warning) never do: the scheduler's SIGKILL follows anyway.
  g_stop.store(true);
  if (signal == SIGINT) std::signal(SIGINT, SIG_DFL);
}

struct NodeOptionsCli {
  std::string workflow;
  std::string node;
  std::string cache = "grainsweep-cache";
  int threads = 1;
  bool wait = false;
  bool quiet = false;
  double interval = 30.0;
};

constexpr int kExitStopped = 130, kExitBusy = 75, kExitInputMissing = 4, kExitFailed = 1;

int run_node(const NodeOptionsCli& o) {
  // From the start: a stop requested while the cache is opened means the node never starts.
  for (int s : {SIGINT, SIGTERM, SIGUSR1}) std::signal(s, on_node_stop_signal);
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  const std::size_t k = pipeline::resolve_node(w.campaign, o.node);
  const pipeline::NodeSpec& node = w.campaign.nodes[k];
  std::printf("grainsweep node: %s (key %s) of campaign %s, cache %s\n", node.label.c_str(),
              node.key.substr(0, 12).c_str(), w.workflow.name.c_str(), o.cache.c_str());
  std::fflush(stdout);

  pipeline::ConsoleObserver observer(stdout, o.interval, o.quiet);
  pipeline::CacheStore store(o.cache);
  store.warn = [&observer](const std::string& text) { observer.warning(text); };
  store.open(pipeline::CacheAccess::write);
  pipeline::CacheLock lock(o.cache, pipeline::CacheLock::Mode::shared, /*wait=*/true, "node");

  if (store.check(node.key).state == pipeline::CacheStore::State::valid) {
    pipeline::NodeReport cached;
    cached.outcome = pipeline::NodeOutcome::cached;
    observer.finished(node, cached);
    return 0;
  }
  for (std::size_t in : node.inputs) {
    const pipeline::NodeSpec& input = w.campaign.nodes[in];
    if (store.check(input.key).state != pipeline::CacheStore::State::valid) {
      std::fprintf(stderr,
                   "grainsweep: the input %s of %s is not in the cache %s; compute it first "
                   "(grainsweep node with its label) or run the whole campaign\n",
                   input.label.c_str(), node.label.c_str(), o.cache.c_str());
      return kExitInputMissing;
    }
  }

  pipeline::ComputeOptions options;
  options.threads = o.threads;
  options.interrupt = &g_stop;
  options.wait_for_lock = o.wait;
  options.command = "node";
  const pipeline::NodeReport r = pipeline::compute_node(w.campaign, k, store, options, observer);
  for (int s : {SIGINT, SIGTERM, SIGUSR1}) std::signal(s, SIG_DFL);
  observer.finished(node, r);
  switch (r.outcome) {
    case pipeline::NodeOutcome::ran:
      std::printf("node %s: ran in %s, %s DEM steps%s\n", node.label.c_str(),
                  pipeline::format_duration(r.wall_seconds).c_str(),
                  pipeline::format_count(r.steps).c_str(), r.resumed ? " (resumed)" : "");
      return 0;
    case pipeline::NodeOutcome::cached:
      return 0;
    case pipeline::NodeOutcome::interrupted:
      std::printf("node %s: stopped after %s (%s DEM steps); rerun to resume from its checkpoint\n",
                  node.label.c_str(), pipeline::format_duration(r.wall_seconds).c_str(),
                  pipeline::format_count(r.steps).c_str());
      return kExitStopped;
    case pipeline::NodeOutcome::busy:
      std::fprintf(stderr, "grainsweep: %s is %s (pass --wait to wait for it)\n",
                   node.label.c_str(), r.error.c_str());
      return kExitBusy;
    default:
      std::fprintf(stderr, "grainsweep: node %s failed: %s\n", node.label.c_str(), r.error.c_str());
      return kExitFailed;
  }
}

}  // namespace

void add_node_command(CLI::App& app) {
  auto [cmd, opt] = add_subcommand<NodeOptionsCli>(
      app, "node",
      "Compute exactly one node of a campaign from its cached inputs (what a cluster job runs); "
      "exit 0 done, 130 stopped at a checkpoint, 75 busy elsewhere, 4 an input is missing, "
      "1 failed");
  add_workflow_argument(cmd, opt->workflow, "Workflow JSON (docs/workflow-format.md)")->required();
  cmd->add_option("node", opt->node,
                  "The node's label (as grainsweep status prints it) or key (at least 8 leading "
                  "hex digits)")
      ->required();
  add_cache_option(cmd, opt->cache);
  cmd->add_option("--threads,-j", opt->threads, "Stepper threads of a DEM node")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--wait", opt->wait,
                "When another process is computing the node, wait for it instead of exiting 75");
  cmd->add_flag("--quiet,-q", opt->quiet, "Print only failures and the last line");
  add_progress_interval_option(cmd, opt->interval);
  exit_with(cmd, [opt] { return run_node(*opt); });
}

}  // namespace gs::cli
