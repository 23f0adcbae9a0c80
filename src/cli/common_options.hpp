#pragma once
// Options that several commands take, declared once so that their names, defaults shown, help
// and checks cannot differ between commands.

#include <CLI/CLI.hpp>

#include <string>

namespace gs::cli {

/// --cache DIR, the campaign cache (its default shown in --help).
CLI::Option* add_cache_option(CLI::App* cmd, std::string& cache);

/// --progress-interval SECONDS between progress lines, in (0, 1e6].
CLI::Option* add_progress_interval_option(CLI::App* cmd, double& interval);

/// --python, the interpreter that runs the plotting script (pipeline/report/python_runner.hpp
/// chooses one when it is empty).
CLI::Option* add_python_option(CLI::App* cmd, std::string& python);

/// The positional WORKFLOW: an existing file; `description` says what it holds and what its
/// absence means for this command.
CLI::Option* add_workflow_argument(CLI::App* cmd, std::string& workflow,
                                   const std::string& description);

}  // namespace gs::cli
