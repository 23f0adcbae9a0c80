#pragma once
// Running an external program (sbatch, squeue, scontrol) and capturing what it prints. The
// program is looked up on PATH; arguments are passed as they are, never through a shell.

#include <string>
#include <vector>

namespace gs::pipeline {

struct ProcessResult {
  int status = -1;  ///< exit status; 128 + signal when killed; -1 when it could not start
  std::string out, err;
  bool ok() const { return status == 0; }
};

/// Runs `argv` (argv[0] on PATH) to completion; stdin is /dev/null.
ProcessResult run_process(const std::vector<std::string>& argv);

/// "sbatch --parsable 'a b'": the command line for messages, shell-quoted where needed.
std::string command_line(const std::vector<std::string>& argv);

}  // namespace gs::pipeline
