#pragma once
// A workflow command in a build without the workflow engine (GRAINSWEEP_WITH_ANALYSIS=OFF): it
// exists, says why it cannot run, and exits 1.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>

namespace gs::cli {

inline void add_unavailable_command(CLI::App& app, const char* name, const char* description) {
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->allow_extras();
  cmd->callback([] {
    std::fprintf(stderr,
                 "grainsweep: this build has no workflow engine (configured with "
                 "GRAINSWEEP_WITH_ANALYSIS=OFF)\n");
    std::exit(1);
  });
}

}  // namespace gs::cli
