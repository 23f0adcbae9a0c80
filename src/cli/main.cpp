// grainsweep: DEM campaigns on confined granular packings driven by acoustic vibration.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli/bench_command.hpp"
#include "cli/import_command.hpp"
#include "cli/node_command.hpp"
#include "cli/pipeline_unavailable.hpp"
#include "cli/protocol_command.hpp"
#include "cli/report_command.hpp"
#include "cli/run_command.hpp"
#include "cli/scene_command.hpp"
#include "cli/version.hpp"
#include "cli/workflow_commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"grainsweep: fast DEM of confined granular packings under acoustic drive"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] { return gs::cli::version_text(); });
  gs::cli::add_scene_command(app);
  gs::cli::add_bench_command(app);
  gs::cli::add_import_command(app);
#ifdef GS_WITH_PIPELINE
  gs::cli::add_protocol_command(app);
  gs::cli::add_run_command(app);
  gs::cli::add_node_command(app);
  gs::cli::add_workflow_commands(app);
  gs::cli::add_report_command(app);
#else
  for (const char* name : {"protocol", "run", "node"})
    gs::cli::add_unavailable_command(app, name, "not in this build");
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {
    // A value outside its stated range (cli/option_checks.hpp) is bad input like any other.
    std::fprintf(stderr, "grainsweep: input error: %s\n", e.what());
    return 2;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const gs::InputError& e) {
    std::fprintf(stderr, "grainsweep: input error: %s\n", e.what());
    return 2;
  } catch (const gs::NumericalError& e) {
    std::fprintf(stderr, "grainsweep: numerical error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grainsweep: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
