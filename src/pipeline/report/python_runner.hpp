#pragma once
// The report's plotting runs in Python (matplotlib): finding an interpreter that has it, and
// running a child process.

#include <string>
#include <vector>

namespace gs::pipeline {

/// Starts `argv` (argv[0] looked up in PATH) and waits for it. Returns its exit status, 128 +
/// the signal when one killed it, or -1 when it could not be started. `quiet` sends its output
/// to /dev/null; otherwise it writes to this process's stdout and stderr.
int run_child(const std::vector<std::string>& argv, bool quiet = false);

/// The interpreter that draws the report: `requested` when not empty, else GRAINSWEEP_PYTHON
/// when set, else the first of /usr/bin/python3, python3 and python (Debian's python3 has
/// python3-matplotlib; one found first on PATH, such as a pyenv build, may not) that imports
/// matplotlib. Throws std::runtime_error naming the Debian package and what was tried.
std::string find_plotting_python(const std::string& requested);

}  // namespace gs::pipeline
