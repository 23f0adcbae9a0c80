// Every JSON example the format documents show is accepted by the code that reads that format,
// so the documents and the readers cannot disagree:
//  * each fenced ```json block of docs/workflow-format.md is a whole workflow (validated and
//    expanded as `grainsweep validate` does), each one of docs/scene-format.md a whole scene;
//  * each JSON object or array quoted in a row of the workflow document's key tables is the
//    value of that row's key (in its section: `samples`, `sweeps`, ...), placed in a minimal
//    workflow and validated.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/columns.hpp"
#include "core/error.hpp"
#include "dem/material.hpp"
#include "io/scene_json.hpp"
#include "pipeline/graph/campaign.hpp"
#include "pipeline/stages/sweep_records.hpp"
#include "pipeline/workflow/parse_workflow.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

std::vector<std::string> document_lines(const std::string& name) {
  std::ifstream in(std::string(GS_SOURCE_DIR) + "/docs/" + name);
  EXPECT_TRUE(in) << "cannot read docs/" << name;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

struct Example {
  std::string where;  ///< "docs/x.md:LINE" (and the key, for table values)
  std::string text;
};

/// The ```json blocks of a document.
std::vector<Example> fenced_json(const std::string& name) {
  std::vector<Example> out;
  const std::vector<std::string> lines = document_lines(name);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (lines[k] != "```json") continue;
    Example e{"docs/" + name + ":" + std::to_string(k + 1), ""};
    while (++k < lines.size() && lines[k] != "```") e.text += lines[k] + "\n";
    out.push_back(e);
  }
  return out;
}

/// Sets `value` at a dotted key under `section` ("" for the top level; "sweeps" is the first
/// sweep of a minimal sweep list).
json workflow_with(const std::string& section, const std::string& key, const json& value) {
  json doc = json::object();
  json* at = &doc;
  if (section == "sweeps") {
    doc["sweeps"] = json::array({{{"amplitudes", {1e-7}}}});
    at = &doc["sweeps"][0];
  } else if (!section.empty()) {
    at = &doc[section];
  }
  std::stringstream parts(key);
  std::vector<std::string> names;
  for (std::string part; std::getline(parts, part, '.');) names.push_back(part);
  for (std::size_t k = 0; k + 1 < names.size(); ++k) at = &(*at)[names[k]];
  (*at)[names.back()] = value;
  return doc;
}

/// The JSON objects and arrays quoted in the key tables of docs/workflow-format.md, each as a
/// minimal workflow that carries it. `<stage>` in a key stands for each preparation stage.
std::vector<std::pair<Example, json>> table_values() {
  std::vector<std::pair<Example, json>> out;
  const std::vector<std::string> lines = document_lines("workflow-format.md");
  const std::regex section_heading(R"(^### `(\w+)`)"), row(R"(^\| `([<>\w.]+)` \|(.*)$)"),
      quoted("`([^`]+)`");
  std::string section;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::smatch m;
    // Key tables sit under "## Top level" and the "### `section`" headings; other "## "
    // sections are prose (their tables name keys by full path, not by value).
    if (lines[k].rfind("## ", 0) == 0) section = lines[k] == "## Top level" ? "" : "-";
    if (std::regex_search(lines[k], m, section_heading)) section = m[1];
    if (section == "-" || !std::regex_search(lines[k], m, row)) continue;
    const std::string key = m[1], cells = m[2];
    for (auto q = std::sregex_iterator(cells.begin(), cells.end(), quoted);
         q != std::sregex_iterator(); ++q) {
      const json value = json::parse((*q)[1].str(), nullptr, false);
      if (value.is_discarded() || !(value.is_object() || value.is_array())) continue;
      std::vector<std::string> keys = {key};
      if (key.rfind("<stage>.", 0) == 0) {
        keys.clear();
        for (const char* stage : {"compaction", "perturbation", "relaxation"})
          keys.push_back(stage + key.substr(7));
      }
      for (const std::string& full : keys) {
        Example e{"docs/workflow-format.md:" + std::to_string(k + 1) + " (" +
                      (section.empty() ? "" : section + ".") + full + ")",
                  (*q)[1].str()};
        out.push_back({e, workflow_with(section, full, value)});
      }
    }
  }
  return out;
}

void expect_valid_workflow(const Example& e, const json& doc) {
  try {
    const Workflow w = parse_workflow(doc, "example");
    EXPECT_FALSE(expand(w).nodes.empty()) << e.where;
  } catch (const InputError& error) {
    ADD_FAILURE() << e.where << ": the documented example is refused: " << error.what() << "\n"
                  << e.text;
  }
}

TEST(DocExamples, EveryWorkflowBlockValidates) {
  const std::vector<Example> blocks = fenced_json("workflow-format.md");
  EXPECT_GE(blocks.size(), 3u) << "the workflow document lost its examples";
  for (const Example& e : blocks) {
    const json doc = json::parse(e.text, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << e.where << ": not valid JSON:\n" << e.text;
    expect_valid_workflow(e, doc);
  }
}

TEST(DocExamples, EveryValueQuotedInTheWorkflowTablesValidates) {
  const auto values = table_values();
  // frequencies, box, seeds, probe, the three stage servos, sweeps: a shrinking count means the
  // tables changed shape and this test no longer reads them.
  EXPECT_GE(values.size(), 8u);
  for (const auto& [e, doc] : values) expect_valid_workflow(e, doc);
}

TEST(DocExamples, TheDocumentedMaterialAndIntegrationDefaultsAreTheCodes) {
  // The default column of the `material` and `integration` tables starts with the number the
  // reader uses when the key is absent.
  const Workflow w = parse_workflow(json::object(), "defaults");
  const dem::Material& m = w.samples.packing.material;
  const dem::StepSettings& st = w.samples.packing.settings;
  const std::map<std::string, double> code = {{"youngs_modulus", m.youngs_modulus},
                                              {"poisson_ratio", m.poisson_ratio},
                                              {"density", m.density},
                                              {"friction", m.friction},
                                              {"rolling_friction", m.rolling_friction},
                                              {"restitution", m.restitution},
                                              {"air_damping", m.air_damping},
                                              {"dt", st.dt},
                                              {"skin", st.skin},
                                              {"overlap_limit", st.overlap_limit}};
  const std::vector<std::string> lines = document_lines("workflow-format.md");
  const std::regex row(R"(^\| `(\w+)` \| ([-+0-9.eE]+)[ |])");
  std::string section;
  std::set<std::string> seen;
  for (const std::string& line : lines) {
    if (line.rfind("### `", 0) == 0) section = line;
    if (section != "### `material`" && section != "### `integration`") continue;
    std::smatch match;
    if (!std::regex_search(line, match, row) || !code.count(match[1])) continue;
    const double documented = std::stod(match[2]);
    EXPECT_NEAR(documented, code.at(match[1]), 1e-9 * std::abs(code.at(match[1])))
        << "docs/workflow-format.md, " << match[1] << ": documented " << match[2].str();
    seen.insert(match[1]);
  }
  EXPECT_EQ(seen.size(), code.size()) << "a default row is missing or changed shape";
}

/// The (column, unit) rows of the table under `### <section>` in docs/records-format.md.
std::vector<std::pair<std::string, std::string>> record_table(const std::string& section) {
  std::vector<std::pair<std::string, std::string>> rows;
  bool inside = false;
  const std::regex row(R"(^\| `([a-z_0-9]+)` \| ([^|]*) \|)");
  for (const std::string& line : document_lines("records-format.md")) {
    if (line.rfind("### ", 0) == 0) inside = line == "### " + section;
    std::smatch m;
    if (inside && std::regex_search(line, m, row)) {
      std::string unit = m[2].str();
      while (!unit.empty() && unit.back() == ' ') unit.pop_back();
      while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
      rows.emplace_back(m[1].str(), unit);
    }
  }
  return rows;
}

TEST(DocExamples, TheRecordTablesAreTheCodes) {
  for (const auto& [section, columns] :
       {std::pair{std::string("Scalars"), ac_step_scalar_columns()},
        std::pair{std::string("Series"), ac_step_series_columns()}}) {
    std::vector<std::pair<std::string, std::string>> code;
    for (const RecordColumn& c : columns) code.emplace_back(c.name, c.unit);
    EXPECT_EQ(record_table(section), code) << "docs/records-format.md, ### " << section;
  }
}

TEST(DocExamples, TheAnalysisUnitsAreTheCodes) {
  // (table, column, unit) of every dimensional column the analysis stages store.
  std::set<std::tuple<std::string, std::string, std::string>> code, documented;
  analysis::Spectrum spectrum;
  spectrum.omega = spectrum.local_strain = spectrum.phase = spectrum.drive_strain =
      spectrum.transfer = spectrum.coordination = spectrum.slipping_ratio =
          spectrum.kinetic_energy = {1.0};
  for (const auto& [table, t] :
       {std::pair{"spectrum", analysis::to_table(spectrum)},
        std::pair{"peaks", analysis::to_table(analysis::PeakSearch{})},
        std::pair{"modes", analysis::to_table(analysis::ModeTracking{})},
        std::pair{"moduli", analysis::to_table(analysis::ElasticModuli{})}})
    for (std::size_t c = 0; c < t.cols(); ++c)
      if (!t.units[c].empty()) code.emplace(table, t.names[c], t.units[c]);
  bool inside = false;
  const std::regex row(R"(^\| `([a-z_]+)` \| (.*) \| ([^|]+) \|$)");
  const std::regex name("`([a-z_0-9]+)`");
  for (const std::string& line : document_lines("export-format.md")) {
    if (line.rfind("#", 0) == 0) inside = line == "### Units of the analysis columns";
    std::smatch m;
    if (!inside || !std::regex_search(line, m, row)) continue;
    const std::string columns = m[2].str();
    for (auto it = std::sregex_iterator(columns.begin(), columns.end(), name);
         it != std::sregex_iterator(); ++it)
      documented.emplace(m[1].str(), (*it)[1].str(), m[3].str());
  }
  EXPECT_EQ(documented, code) << "docs/export-format.md, ### Units of the analysis columns";
}

TEST(DocExamples, EveryDocumentedFrequencyFormIsAccepted) {
  // The three forms the sweeps table names, with the same frequencies.
  for (const char* form : {R"([1e5, 2e5, 3e5])", R"({"from": 1e5, "to": 3e5, "step": 1e5})",
                           R"({"from": 1e5, "to": 3e5, "count": 3, "spacing": "linear"})"}) {
    const json doc = workflow_with("sweeps", "frequencies", json::parse(form));
    const Workflow w = parse_workflow(doc, "forms");
    ASSERT_EQ(w.sweeps.size(), 1u) << form;
    EXPECT_EQ(w.sweeps[0].omegas, (std::vector<Real>{1e5, 2e5, 3e5})) << form;
  }
}

TEST(DocExamples, EverySceneBlockIsAccepted) {
  const std::vector<Example> blocks = fenced_json("scene-format.md");
  EXPECT_GE(blocks.size(), 2u) << "the scene document lost its examples";
  for (const Example& e : blocks) {
    const json doc = json::parse(e.text, nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << e.where << ": not valid JSON:\n" << e.text;
    try {
      const io::Scene scene = io::parse_scene(doc);
      EXPECT_GT(scene.state.particles.size(), 0u) << e.where;
    } catch (const InputError& error) {
      ADD_FAILURE() << e.where << ": the documented scene is refused: " << error.what();
    }
  }
}

}  // namespace
}  // namespace gs::pipeline
