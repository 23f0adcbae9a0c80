#include "pipeline/report/python_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

#include "core/error.hpp"

extern char** environ;

namespace gs::pipeline {

int run_child(const std::vector<std::string>& argv, bool quiet) {
  std::vector<std::string> args = argv;
  std::vector<char*> raw;
  for (std::string& a : args) raw.push_back(a.data());
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

namespace {

constexpr const char* kInstallHint =
    "install the Debian package python3-matplotlib (scripts/install-deps.sh installs it), or "
    "name an interpreter that has matplotlib with --python or GRAINSWEEP_PYTHON";

/// "" when `python` imports matplotlib, else why not.
std::string matplotlib_problem(const std::string& python) {
  const int rc = run_child({python, "-c", "import matplotlib, numpy"}, true);
  if (rc == 0) return "";
  if (rc == -1 || rc == 127) return "not found";
  return "cannot import matplotlib";
}

}  // namespace

std::string find_plotting_python(const std::string& requested) {
  std::string chosen = requested, source = "--python";
  if (chosen.empty()) {
    const char* env = std::getenv("GRAINSWEEP_PYTHON");
    if (env && *env) chosen = env, source = "GRAINSWEEP_PYTHON";
  }
  if (!chosen.empty()) {
    const std::string problem = matplotlib_problem(chosen);
    if (problem.empty()) return chosen;
    throw std::runtime_error(msg("matplotlib is needed to draw the report, but ", source, " = ",
                                 chosen, ": ", problem, "; ", kInstallHint));
  }
  std::string tried;
  for (const char* candidate : {"/usr/bin/python3", "python3", "python"}) {
    const std::string problem = matplotlib_problem(candidate);
    if (problem.empty()) return candidate;
    tried += msg(tried.empty() ? "" : ", ", candidate, " (", problem, ")");
  }
  throw std::runtime_error(
      msg("matplotlib is needed to draw the report, and no Python "
          "interpreter here has it (tried ",
          tried, "): ", kInstallHint));
}

}  // namespace gs::pipeline
