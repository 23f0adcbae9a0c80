#include "cli/common_options.hpp"

#include "cli/option_checks.hpp"

namespace gs::cli {

CLI::Option* add_cache_option(CLI::App* cmd, std::string& cache) {
  return cmd->add_option("--cache", cache, "Cache directory")->capture_default_str();
}

CLI::Option* add_progress_interval_option(CLI::App* cmd, double& interval) {
  return cmd->add_option("--progress-interval", interval, "Seconds between progress lines")
      ->capture_default_str()
      ->check(positive_real("an interval", "s", 1e6));
}

CLI::Option* add_python_option(CLI::App* cmd, std::string& python) {
  return cmd->add_option("--python", python,
                         "Python interpreter with matplotlib (default: GRAINSWEEP_PYTHON, else "
                         "the first of /usr/bin/python3, python3, python that imports it)");
}

CLI::Option* add_workflow_argument(CLI::App* cmd, std::string& workflow,
                                   const std::string& description) {
  return cmd->add_option("workflow", workflow, description)->check(input_file());
}

}  // namespace gs::cli
