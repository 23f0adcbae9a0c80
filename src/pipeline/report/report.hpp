#pragma once
// `grainsweep report`: the paper's figures from the cache. The campaign is exported to
// DIR/data (export.hpp, docs/export-format.md), the plotting script (plot_report.py, embedded
// in the binary) is saved as DIR/plot_report.py and run on that export with an interpreter
// that has matplotlib; it writes DIR/figures/ (PNG, SVG and sidecar CSV per figure),
// DIR/figures.json and DIR/report.md (docs/report.md).

#include <string>
#include <utility>
#include <vector>

#include "pipeline/report/export.hpp"

namespace gs::pipeline {

struct ReportOptions {
  std::string python;  ///< interpreter; empty: find_plotting_python's search
};

struct ReportResult {
  ExportReport exported;
  std::string python;                                          ///< the interpreter that drew
  std::vector<std::string> drawn;                              ///< figure ids
  std::vector<std::pair<std::string, std::string>> not_drawn;  ///< figure id, reason
};

/// The plotting script: the file GRAINSWEEP_REPORT_SCRIPT names when set (for working on the
/// script without rebuilding), else the copy embedded at build time.
std::string plot_script_text();

/// Throws std::runtime_error when no interpreter has matplotlib (before anything is written)
/// or when the script fails.
ReportResult write_report(const Workflow& workflow, const Campaign& campaign, CacheStore& store,
                          const std::string& directory, const ReportOptions& options);

}  // namespace gs::pipeline
