#include "cli/workflow_commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"
#include "pipeline/exec/console_observer.hpp"
#include "pipeline/exec/executor.hpp"
#include "pipeline/report/export.hpp"
#include "pipeline/report/gc.hpp"
#include "pipeline/report/status.hpp"
#include "pipeline/store/cache_lock.hpp"
#include "pipeline/workflow/parse_workflow.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

namespace {

struct Options {
  std::string workflow;
  std::vector<std::string> workflows;
  std::string cache = "grainsweep-cache";
  std::string to;
  double rate = 0;  ///< bead-steps/s per core; 0: measured from the cache (print_status)
  int threads = 0;
  bool wait = false;
  bool dry_run = false;
};

void validate(const Options& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  std::size_t sweeps = 0;
  for (const auto& n : w.campaign.nodes) sweeps += n.kind == pipeline::StageKind::sweep;
  std::printf("%s: valid; campaign %s expands into %zu nodes (%zu sweeps)\n", w.source.c_str(),
              w.workflow.name.c_str(), w.campaign.nodes.size(), sweeps);
  if (const std::string warning = pipeline::time_step_warning(w.workflow); !warning.empty())
    std::printf("warning: %s\n", warning.c_str());
}

void status(const Options& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  pipeline::CacheStore store(o.cache);
  store.open(pipeline::CacheAccess::read);
  const pipeline::CampaignStatus s = pipeline::campaign_status(w.campaign, store);
  pipeline::print_status(stdout, w.campaign, s, o.rate,
                         o.threads > 0 ? o.threads : pipeline::default_threads());
}

int export_results(const Options& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  pipeline::CacheStore store(o.cache);
  store.open(pipeline::CacheAccess::read);
  std::unique_ptr<pipeline::CacheLock> lock;
  if (store.exists())
    lock = std::make_unique<pipeline::CacheLock>(o.cache, pipeline::CacheLock::Mode::shared, o.wait,
                                                 "export");
  const pipeline::ExportReport r = pipeline::export_campaign(w.workflow, w.campaign, store, o.to);
  std::printf("exported %zu files to %s\n", r.files.size(), o.to.c_str());
  if (!r.missing.empty()) {
    std::printf(
        "%zu of %zu nodes are not in the cache yet (run the workflow first); their "
        "results are absent:\n",
        r.missing.size(), w.campaign.nodes.size());
    for (const auto& m : r.missing) std::printf("  %s\n", m.c_str());
    return 4;
  }
  return 0;
}

void gc(const Options& o) {
  std::vector<pipeline::Campaign> keep;
  for (const std::string& f : o.workflows) keep.push_back(pipeline::load_campaign(f).campaign);
  pipeline::CacheStore store(o.cache);
  store.open(pipeline::CacheAccess::read);  // an absent cache is not created
  if (!store.exists()) {
    std::printf("no cache at %s: nothing to do\n", o.cache.c_str());
    return;
  }
  store.open(pipeline::CacheAccess::write);
  pipeline::CacheLock lock(o.cache, pipeline::CacheLock::Mode::exclusive, o.wait, "gc");
  const pipeline::GcReport r = pipeline::collect_garbage(store, keep, o.dry_run);
  std::printf(
      "%s %d entries and %d checkpoints (%.3g MB); kept %d entries referenced by %zu "
      "workflow(s)\n",
      o.dry_run ? "would remove" : "removed", r.entries_removed, r.partials_removed,
      double(r.bytes_freed) / 1e6, r.entries_kept, o.workflows.size());
}

}  // namespace

void add_workflow_commands(CLI::App& app) {
  auto [v, opt] = add_subcommand<Options>(
      app, "validate", "Check a workflow file (docs/workflow-format.md) without running anything");
  add_workflow_argument(v, opt->workflow, "Workflow JSON")->required();
  v->callback([opt] { validate(*opt); });

  CLI::App* s = app.add_subcommand(
      "status", "Every node of a campaign with its cache state, key and estimated DEM cost");
  add_workflow_argument(s, opt->workflow, "Workflow JSON (default: the embedded demo)");
  add_cache_option(s, opt->cache);
  s->add_option("--rate", opt->rate,
                msg("Bead-steps per second per core for the time estimate (default: the rate the "
                    "campaign's cached DEM nodes ran at, else ",
                    pipeline::kDefaultBeadStepRate, ")"))
      ->check(positive_real("a rate", "bead-steps/s", 1e15));
  // Only an estimate: any count of threads or cluster jobs, not just this machine's.
  s->add_option("--threads,-j", opt->threads,
                "Threads or cluster jobs of one CPU for the wall-time estimate")
      ->check(integer_in(1, 1000000, "a count of threads or jobs"));
  s->callback([opt] { status(*opt); });

  CLI::App* e = app.add_subcommand(
      "export", "Write a campaign's results (CSV tables, JSON summary, snapshots) from the cache");
  add_workflow_argument(e, opt->workflow, "Workflow JSON (default: the embedded demo)");
  e->add_option("--to", opt->to, "Target directory")->required()->check(output_directory());
  add_cache_option(e, opt->cache);
  e->add_flag("--wait", opt->wait, "Wait while gc holds the cache");
  exit_with(e, [opt] { return export_results(*opt); });

  CLI::App* g = app.add_subcommand(
      "gc", "Remove the cache entries that none of the given workflows references");
  g->add_option("workflows", opt->workflows, "Workflows whose entries are kept")
      ->required()
      ->check(input_file());
  add_cache_option(g, opt->cache);
  g->add_flag("--dry-run", opt->dry_run, "Only report what would be removed");
  g->add_flag("--wait", opt->wait, "Wait until no run, node or export uses the cache");
  g->callback([opt] { gc(*opt); });
}

}  // namespace gs::cli
