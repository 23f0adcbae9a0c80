#pragma once
// A subcommand's action that returns an exit status: the status reaches the shell after stdout
// and stderr are flushed, so the last lines (the summary a script reads) are never lost.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <functional>

namespace gs::cli {

inline void exit_with(CLI::App* command, std::function<int()> action) {
  command->callback([action = std::move(action)] {
    const int code = action();
    std::fflush(stdout);
    std::fflush(stderr);
    if (code != 0) std::exit(code);
  });
}

}  // namespace gs::cli
