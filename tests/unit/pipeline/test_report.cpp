// `grainsweep report` on a real (tiny) cached campaign: every figure the campaign supports is
// drawn, the others are listed with their reason, the sidecars hold rows of the exported tables,
// and a missing matplotlib is an error that names the package. A synthetic export holding every
// column the report can read (harmonics, flags, mode shapes, three frictions) draws all figures.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "pipeline/report/python_runner.hpp"
#include "report_fixture.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::set<std::string> kAllFigures = {"fig2_moduli",
                                           "fig3_sweeps",
                                           "fig4_resonance",
                                           "fig5_mode_shapes",
                                           "fig6_velocity_ratio",
                                           "fig7_contacts_vs_omega",
                                           "fig8_coordination_at_resonance",
                                           "fig9_friction"};

std::string test_dir() {
  return test::fresh_dir(std::string("report-") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

/// Every sidecar is a set of rows of its source table: same cells, verbatim.
void expect_sidecars_are_export_rows(const std::string& report, const std::string& data) {
  const json figures = json::parse(test::read_file(report + "/figures.json")).at("figures");
  int checked = 0;
  for (const json& f : figures) {
    if (f.at("status") != "drawn") continue;
    for (const std::string file : f.at("files")) {
      ASSERT_TRUE(fs::exists(report + "/" + file)) << file;
      EXPECT_GT(fs::file_size(report + "/" + file), 1000u) << file;
    }
    ASSERT_FALSE(f.at("sidecars").empty()) << f.at("id");
    for (const json& s : f.at("sidecars")) {
      const test::Csv side = test::read_csv(report + "/figures/" + s.at("file").get<std::string>());
      const test::Csv source = test::read_csv(data + "/" + s.at("source").get<std::string>());
      EXPECT_FALSE(side.rows.empty()) << s.at("file");
      EXPECT_EQ(side.rows.size(), s.at("rows").get<std::size_t>());
      std::vector<std::size_t> at;
      for (const std::string& h : side.header) {
        at.push_back(source.column(h));
        ASSERT_LT(at.back(), source.header.size()) << s.at("file") << ": " << h;
      }
      std::set<std::vector<std::string>> projected;
      for (const auto& row : source.rows) {
        std::vector<std::string> p;
        for (std::size_t k : at) p.push_back(row[k]);
        projected.insert(p);
      }
      for (const auto& row : side.rows) {
        EXPECT_TRUE(projected.count(row))
            << s.at("file") << ": a row that is not in " << s.at("source");
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(Report, DrawsWhatTheCampaignSupportsAndListsTheRest) {
  const test::CachedCampaign c = test::cached_report_campaign();
  const std::string out = test_dir() + "/report";
  // What an earlier report in the same directory could have left: a table this campaign does not
  // write and a friction figure it cannot have. Neither may be read or shown.
  fs::create_directories(out + "/data");
  fs::create_directories(out + "/figures");
  std::ofstream(out + "/data/stale_table.csv") << "seed,stress_Pa\n3,1e+05\n";
  std::ofstream(out + "/figures/fig9_friction.png") << "stale";
  ASSERT_EQ(test::run_grainsweep({"report", c.workflow, "--cache", c.cache, "--to", out}, c.log), 0)
      << test::read_file(c.log);
  EXPECT_FALSE(fs::exists(out + "/data/stale_table.csv"));
  const json doc = json::parse(test::read_file(out + "/figures.json"));
  std::set<std::string> drawn, listed;
  const std::string md = test::read_file(out + "/report.md");
  for (const json& f : doc.at("figures")) {
    const std::string id = f.at("id");
    if (f.at("status") == "drawn") {
      drawn.insert(id);
      EXPECT_NE(md.find("figures/" + id + ".png"), std::string::npos) << id;
      EXPECT_NE(md.find(f.at("caption").get<std::string>()), std::string::npos) << id;
    } else {
      listed.insert(id);
      const std::string reason = f.at("reason");
      EXPECT_FALSE(reason.empty()) << id;
      EXPECT_NE(md.find(reason), std::string::npos) << id << " is not listed with its reason";
      EXPECT_FALSE(fs::exists(out + "/figures/" + id + ".png")) << id;
    }
  }
  // The tiny campaign has one friction: Fig. 9 cannot be drawn.
  EXPECT_EQ(listed, (std::set<std::string>{"fig9_friction"}));
  std::set<std::string> all = drawn;
  all.insert(listed.begin(), listed.end());
  EXPECT_EQ(all, kAllFigures);
  for (const json& f : doc.at("figures")) {
    const std::string reason = f.at("reason");
    if (f.at("id") == "fig9_friction") {
      EXPECT_NE(reason.find("one friction"), std::string::npos) << reason;
    }
  }
  EXPECT_NE(md.find("| quantity | paper | ours | agreement |"), std::string::npos);
  EXPECT_NE(md.find("K exponent"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/data/steps.csv"));
  EXPECT_TRUE(fs::exists(out + "/plot_report.py"));
  expect_sidecars_are_export_rows(out, out + "/data");
}

TEST(Report, MissingMatplotlibIsAnErrorNamingThePackage) {
  const test::CachedCampaign c = test::cached_report_campaign();
  const std::string dir = test_dir();
  // A matplotlib package that fails to import shadows the real one for every interpreter.
  fs::create_directories(dir + "/shadow/matplotlib");
  std::ofstream(dir + "/shadow/matplotlib/__init__.py") << "raise ImportError('shadowed')\n";
  ASSERT_EQ(setenv("PYTHONPATH", (dir + "/shadow").c_str(), 1), 0);
  const std::string out = dir + "/report", log = dir + "/log.txt";
  EXPECT_EQ(test::run_grainsweep({"report", c.workflow, "--cache", c.cache, "--to", out}, log), 1);
  const std::string text = test::read_file(log);
  EXPECT_NE(text.find("python3-matplotlib"), std::string::npos) << text;
  EXPECT_NE(text.find("/usr/bin/python3 (cannot import matplotlib)"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written without matplotlib";
  unsetenv("PYTHONPATH");
  // An interpreter named explicitly that does not exist.
  EXPECT_EQ(test::run_grainsweep({"report", c.workflow, "--cache", c.cache, "--to", out, "--python",
                                  dir + "/no-such-python"},
                                 log),
            1);
  const std::string named = test::read_file(log);
  EXPECT_NE(named.find("--python = " + dir + "/no-such-python: not found"), std::string::npos)
      << named;
}

TEST(Report, SyntheticExportWithEveryColumnDrawsEveryFigure) {
  const std::string dir = test_dir(), data = dir + "/data", out = dir + "/report";
  const std::string python = find_plotting_python("");
  ASSERT_EQ(
      run_child(
          {python, std::string(GS_SOURCE_DIR) + "/tests/unit/pipeline/synthetic_export.py", data}),
      0);
  ASSERT_EQ(run_child({python, std::string(GS_SOURCE_DIR) + "/src/pipeline/report/plot_report.py",
                       "--data", data, "--to", out}),
            0);
  const json doc = json::parse(test::read_file(out + "/figures.json"));
  std::set<std::string> drawn;
  for (const json& f : doc.at("figures")) {
    if (f.at("status") == "drawn") {
      drawn.insert(f.at("id"));
    } else {
      ADD_FAILURE() << f.at("id") << ": " << f.at("reason");
    }
  }
  EXPECT_EQ(drawn, kAllFigures);
  expect_sidecars_are_export_rows(out, data);
  for (const json& f : doc.at("figures")) {
    const std::string notes = f.at("notes").dump();
    if (f.at("id") == "fig3_sweeps") {
      // The flagged step is drawn apart and said so; the harmonics are drawn.
      EXPECT_NE(notes.find("1 step flagged confined = 0 (lost confinement) drawn as grey crosses"),
                std::string::npos)
          << notes;
      EXPECT_EQ(notes.find("harmonics not marked"), std::string::npos) << notes;
      EXPECT_NE(f.at("sidecars").at(0).at("columns").dump().find("local_strain_h3"),
                std::string::npos);
    }
    if (f.at("id") == "fig9_friction") {
      // The flagged resonance is left out of the analysis figures.
      const test::Csv side = test::read_csv(out + "/figures/fig9_friction.csv");
      EXPECT_EQ(side.rows.size(), 3u * 4u - 1u);
    }
  }
  // Three frictions: the comparison gives the SCR ratio between the lowest and the highest.
  const std::string md = test::read_file(out + "/report.md");
  EXPECT_NE(md.find("largest <SCR> at mu_s = 0.22 over that at mu_s = 1000"), std::string::npos)
      << md;
  // Three packings with moduli: each stress shows their mean and spread, and the exponents are
  // compared through the seeds' mean (0.375, 0.38, 0.385: mean 0.38, sd 0.005, t(2) = 4.303).
  EXPECT_NE(md.find("With 3 seeds, each stress shows the seeds' mean"), std::string::npos) << md;
  EXPECT_NE(md.find("| K exponent | 0.379 | 0.38 +- 0.005 over 3 seeds (95% CI of the mean "
                    "[0.368, 0.392]); per seed: 0.375 [0.345, 0.405] (seed 1, 3 stresses)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("paper inside the 95% CI of the seeds' mean; paper inside 3 of the 3"),
            std::string::npos)
      << md;
  // A sound-speed table: rho c^2 is set beside M = K + 4G/3 of the same sample.
  EXPECT_NE(md.find("700 kPa (main, mu_s = 0.22): "), std::string::npos) << md;
  EXPECT_NE(md.find("against M = "), std::string::npos) << md;
}

}  // namespace
}  // namespace gs::pipeline
