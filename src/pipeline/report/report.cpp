#include "pipeline/report/report.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "pipeline/embedded_plot_script.hpp"
#include "pipeline/report/python_runner.hpp"

namespace gs::pipeline {

namespace fs = std::filesystem;

std::string plot_script_text() {
  const char* file = std::getenv("GRAINSWEEP_REPORT_SCRIPT");
  if (!file || !*file) return kPlotReportScript;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(msg("GRAINSWEEP_REPORT_SCRIPT = ", file, ": cannot read the file"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ReportResult write_report(const Workflow& workflow, const Campaign& campaign, CacheStore& store,
                          const std::string& dir, const ReportOptions& options) {
  ReportResult result;
  result.python = find_plotting_python(options.python);
  fs::create_directories(dir);
  const std::string data = dir + "/data", script = dir + "/plot_report.py";
  // data/ and figures/ belong to the report: what an earlier report left there (a table of a
  // node kind this campaign lacks, a figure it cannot draw) must not be read or shown again.
  fs::remove_all(data);
  fs::remove_all(dir + "/figures");
  result.exported = export_campaign(workflow, campaign, store, data);
  const std::string text = plot_script_text();
  io::write_text_atomically(script, text);
  const int rc = run_child({result.python, script, "--data", data, "--to", dir});
  if (rc != 0)
    throw std::runtime_error(msg("the plotting script ", script, " (run by ", result.python,
                                 ") failed with exit status ", rc, "; its messages are above"));
  std::ifstream in(dir + "/figures.json");
  const nlohmann::json figures = nlohmann::json::parse(in).at("figures");
  for (const auto& f : figures) {
    if (f.at("status") == "drawn")
      result.drawn.push_back(f.at("id"));
    else
      result.not_drawn.emplace_back(f.at("id"), f.at("reason"));
  }
  return result;
}

}  // namespace gs::pipeline
