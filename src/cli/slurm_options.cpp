#include "cli/slurm_options.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "pipeline/workflow/workflow_source.hpp"

namespace gs::cli {

void add_executor_options(CLI::App* run, ExecutorChoice& c) {
  run->add_option("--executor", c.executor,
                  "local: this machine's threads; slurm: this process coordinates and submits "
                  "each DEM node as an sbatch job (docs/cluster.md)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  run->add_option("--partition", c.slurm.partition, "Slurm partition of the jobs");
  run->add_option("--cpus-per-task", c.slurm.cpus_per_task,
                  "CPUs per job, also the node's stepper threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  run->add_option("--time", c.slurm.time_limit,
                  "Time limit per job (Slurm format, e.g. 12:00:00); a job warned before it "
                  "checkpoints and requeues itself");
  run->add_option("--sbatch-arg", c.slurm.extra,
                  "Another sbatch argument, passed as it is (repeatable, e.g. "
                  "--sbatch-arg=--account=abc)")
      ->allow_extra_args(false);
  run->add_option("--max-jobs", c.slurm.max_jobs, "Jobs queued or running at once (0: no limit)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  run->add_option("--poll-interval", c.slurm.poll_seconds,
                  "Seconds between two looks at squeue and the cache")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
}

pipeline::SlurmRunOptions slurm_run_options(const ExecutorChoice& c, const std::string& file) {
  pipeline::SlurmRunOptions o;
  o.slurm = c.slurm;
  std::error_code ec;
  o.grainsweep_binary = std::filesystem::canonical("/proc/self/exe", ec).string();
  if (ec) throw InputError(msg("cannot find this program's path: ", ec.message()));
  if (file.empty()) {
    o.workflow_text = pipeline::embedded_demo_json();
    o.workflow_name = "demo";
  } else {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(msg("cannot read the workflow ", file));
    o.workflow_text = text.str();
    o.workflow_name = std::filesystem::path(file).stem().string();
  }
  return o;
}

}  // namespace gs::cli
