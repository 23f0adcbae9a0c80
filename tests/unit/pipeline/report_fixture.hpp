#pragma once
// The cached campaign the export and report tests read: the tiny workflow with a third drive
// amplitude (so that the linear, transition and softened panels of Fig. 7 all exist), run once
// by the grainsweep binary into a cache under the build tree and reused by every test (each
// test is its own process; --wait serialises those that start together).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_helpers.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline::test {

struct CachedCampaign {
  std::string workflow, cache, log;
};

inline CachedCampaign cached_report_campaign() {
  const std::string dir = std::string(GS_BINARY_DIR) + "/test-output/pipeline/report-campaign";
  std::filesystem::create_directories(dir);
  nlohmann::json doc = tiny_workflow();
  doc["name"] = "tiny-report";
  doc["sweeps"][0]["amplitudes"] = {2e-7, 6e-7, 2e-6};
  CachedCampaign c{dir + "/tiny-report.json", dir + "/cache", dir + "/run.log"};
  // Written under a unique name and renamed, so that a test starting at the same moment never
  // reads half a file.
  const std::string temporary = c.workflow + "." + std::to_string(::getpid());
  write_json(temporary, doc);
  std::filesystem::rename(temporary, c.workflow);
  EXPECT_EQ(run_grainsweep({"run", c.workflow, "--cache", c.cache, "--wait", "-q"}, c.log), 0)
      << read_file(c.log);
  return c;
}

/// A CSV file as its header and rows of cells (quoted cells unquoted).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    return header.size();
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char ch = line[k];
    if (quoted) {
      if (ch == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        cells.back() += '"';
        ++k;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cells.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  return cells;
}

inline Csv read_csv(const std::string& path) {
  Csv out;
  std::istringstream in(read_file(path));
  std::string line;
  if (std::getline(in, line)) out.header = split_csv_line(line);
  while (std::getline(in, line)) out.rows.push_back(split_csv_line(line));
  return out;
}

}  // namespace gs::pipeline::test
