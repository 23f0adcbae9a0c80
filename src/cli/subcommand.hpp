#pragma once
// A subcommand together with the options object that its option bindings and its callback share.
// CLI11 writes parsed values through the addresses bound at declaration, so the object must
// outlive parsing: the callback keeps it alive by holding the shared pointer.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace gs::cli {

template <class Options>
struct Subcommand {
  CLI::App* command;
  std::shared_ptr<Options> options;
};

template <class Options>
Subcommand<Options> add_subcommand(CLI::App& parent, const std::string& name,
                                   const std::string& description) {
  return {parent.add_subcommand(name, description), std::make_shared<Options>()};
}

}  // namespace gs::cli
