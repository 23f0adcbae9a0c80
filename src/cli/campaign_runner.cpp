#include "cli/campaign_runner.hpp"

#include <cstdio>

#include "cli/stop_signals.hpp"
#include "pipeline/exec/console_observer.hpp"

namespace gs::cli {

LocalRun run_here(const pipeline::LoadedWorkflow& w, const pipeline::CacheOptions& cache,
                  const pipeline::RunOptions& options, double progress_interval, bool quiet,
                  std::function<std::string()> why) {
  if (!why) why = [name = w.workflow.name] { return "the campaign " + name; };
  pipeline::ConsoleObserver console(stdout, progress_interval, quiet);
  LocalRun out;
  {
    StopOnSignals stop(why);
    pipeline::RunOptions with_stop = options;
    with_stop.interrupt = stop.flag();
    out.report = pipeline::run_campaign(w, cache, with_stop, console);
    out.signal_exit = stop.exit_code();
  }
  if (out.signal_exit != 0)
    std::printf("\ninterrupted: rerun the same command to resume from the checkpoints\n");
  pipeline::print_run_summary(stdout, w.campaign, out.report);
  return out;
}

}  // namespace gs::cli
