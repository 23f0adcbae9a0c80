#include "cli/accuracy_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <stdexcept>

#include "cli/campaign_runner.hpp"
#include "cli/command_exit.hpp"
#include "cli/common_options.hpp"
#include "cli/option_checks.hpp"
#include "cli/subcommand.hpp"
#include "core/error.hpp"
#include "pipeline/report/accuracy.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

namespace {

struct AccuracyCli {
  std::string workflow = "workflows/accuracy.json";
  bool quick = false;
  bool from_cache = false;
  std::string cache = "grainsweep-cache";
  std::string to = "accuracy";
  std::string python;
  int threads = 0;
  double interval = 60;
};

/// The summary line's variant: the error-controlled plan.
constexpr const char* kControlled = "controlled";

int accuracy(const AccuracyCli& o) {
  const pipeline::LoadedWorkflow w =
      o.quick ? pipeline::load_campaign_text(pipeline::embedded_accuracy_quick_json(),
                                             "(embedded workflows/accuracy-quick.json)",
                                             "accuracy-quick")
              : pipeline::load_campaign(o.workflow);
  std::printf("grainsweep bench accuracy: campaign %s from %s, %zu nodes, cache %s\n",
              w.workflow.name.c_str(), w.source.c_str(), w.campaign.nodes.size(), o.cache.c_str());
  std::fflush(stdout);
  if (!o.from_cache) {
    pipeline::RunOptions options;
    options.threads = o.threads;
    const LocalRun run = run_here(w, {o.cache, false}, options, o.interval, false);
    if (run.signal_exit != 0) return run.signal_exit;
    // A variant that failed is reported beside the others, not in their place.
    if (!run.report.complete())
      std::printf("warning: the campaign is incomplete; the table compares what was computed\n");
  }

  pipeline::CacheStore store(o.cache);
  const pipeline::AccuracyComparison c = pipeline::compare_sweeps(w.campaign, store);
  pipeline::write_accuracy_tables(c, o.to);
  try {
    if (pipeline::draw_accuracy_figure(o.to, o.python) != 0)
      std::printf("warning: the accuracy figure could not be drawn (see above)\n");
  } catch (const std::runtime_error& e) {
    std::printf("warning: no accuracy figure: %s\n", e.what());
  }
  std::printf("\n%-22s %-12s %9s %6s %4s %12s %12s %9s %9s %8s %8s\n", "reference", "variant",
              "sigma_Pa", "eps_dr", "mode", "omega_ref", "omega", "omega_err", "strain_err",
              "t_ratio", "work");
  double worst = 0, ref_time = 0, var_time = 0;
  bool any = false;
  std::set<std::string> counted;
  for (const pipeline::AccuracyRow& r : c.rows) {
    std::printf("%-22s %-12s %9.4g %6.2g %4d %12.6g %12.6g %+8.3f%% %+8.3f%% %8.2f %8.2f\n",
                r.reference.c_str(), r.variant.c_str(), r.stress, r.drive_strain, r.mode + 1,
                r.ref.omega, r.var.omega, 100 * r.omega_error, 100 * r.strain_error,
                r.simulated_time_ratio, r.dem_step_ratio);
    if (r.variant != kControlled) continue;
    if (r.mode == 0) {
      worst = std::max(worst, r.matched ? std::abs(r.omega_error) : INFINITY);
      any = true;
    }
    if (counted
            .insert(r.reference + "/" + std::to_string(r.stress) + "/" +
                    std::to_string(r.amplitude))
            .second) {
      ref_time += r.ref_cost.simulated_time;
      var_time += r.var_cost.simulated_time;
    }
  }
  for (const std::string& note : c.notes) std::printf("note: %s\n", note.c_str());
  std::printf("tables: %s/accuracy.csv, %s/accuracy.md\n", o.to.c_str(), o.to.c_str());
  if (!any) {
    std::printf("no '--%s' variant with a first mode to compare\n", kControlled);
    return 1;
  }
  // The worst first-mode error of the controlled plans, and their references' simulated time
  // over theirs.
  std::printf("omega1_error=%.6g simulated_time_ratio=%.6g\n", worst, ref_time / var_time);
  return 0;
}

}  // namespace

void add_accuracy_command(CLI::App& bench) {
  auto [a, opt] = add_subcommand<AccuracyCli>(
      bench, "accuracy",
      "Run reference sweeps and their variants, then tabulate error against cost "
      "(docs/accuracy.md)");
  add_workflow_argument(a, opt->workflow, "Workflow JSON of references and '--' variants")
      ->capture_default_str();
  a->add_flag("--quick", opt->quick,
              "The embedded workflows/accuracy-quick.json (a few minutes on 2 cores)");
  a->add_flag("--from-cache", opt->from_cache,
              "Run nothing: compare the pairs the cache already holds (the others are listed)");
  add_cache_option(a, opt->cache);
  a->add_option("--to", opt->to, "Where accuracy.csv, accuracy.md and the figure go")
      ->capture_default_str();
  a->add_option("-j,--threads", opt->threads, "Nodes run at once (0: one per core)")
      ->check(integer_in(0, 4096, "a thread count"));
  add_python_option(a, opt->python);
  add_progress_interval_option(a, opt->interval);
  exit_with(a, [opt] { return accuracy(*opt); });
}

}  // namespace gs::cli
