#include "cli/report_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/subcommand.hpp"
#include "pipeline/report/report.hpp"
#include "pipeline/store/cache_lock.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

namespace {

struct ReportCli {
  std::string workflow;
  std::string cache = "grainsweep-cache";
  std::string to;
  std::string python;
  bool wait = false;
};

int report(const ReportCli& o) {
  const pipeline::LoadedWorkflow w = pipeline::load_campaign(o.workflow);
  pipeline::CacheStore store(o.cache);
  std::unique_ptr<pipeline::CacheLock> lock;
  if (store.exists())
    lock = std::make_unique<pipeline::CacheLock>(o.cache, pipeline::CacheLock::Mode::shared, o.wait,
                                                 "report");
  const pipeline::ReportResult r =
      pipeline::write_report(w.workflow, w.campaign, store, o.to, {o.python});
  std::printf("report: %s/report.md, %zu figures drawn, %zu not drawn (drawn by %s)\n",
              o.to.c_str(), r.drawn.size(), r.not_drawn.size(), r.python.c_str());
  const std::size_t missing = r.exported.missing.size();
  if (missing) {
    std::printf(
        "%zu of %zu nodes are not in the cache yet (run the workflow first); the figures "
        "show what is there\n",
        missing, w.campaign.nodes.size());
    return 4;
  }
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto [r, opt] = add_subcommand<ReportCli>(
      app, "report",
      "Draw the paper's figures (PNG, SVG, CSV) and report.md from the cache (docs/report.md)");
  add_workflow_argument(r, opt->workflow, "Workflow JSON (default: the embedded demo)");
  r->add_option("--to", opt->to, "Target directory")->required();
  add_cache_option(r, opt->cache);
  add_python_option(r, opt->python);
  r->add_flag("--wait", opt->wait, "Wait when another process holds the cache lock");
  exit_with(r, [opt] { return report(*opt); });
}

}  // namespace gs::cli
