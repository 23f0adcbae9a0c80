// The export on a real (tiny) cached campaign: no blank cell in any table, the long-format table
// of AC steps, and the provenance of every result.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "report_fixture.hpp"

namespace gs::pipeline {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    campaign_ = test::cached_report_campaign();
    out_ = test::fresh_dir(std::string("export-") +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name()) +
           "/export";
    ASSERT_EQ(test::run_grainsweep(
                  {"export", campaign_.workflow, "--cache", campaign_.cache, "--to", out_},
                  campaign_.log),
              0)
        << test::read_file(campaign_.log);
  }
  test::CachedCampaign campaign_;
  std::string out_;
};

TEST_F(Export, NoTableHasAnEmptyCell) {
  int tables = 0;
  for (const std::string& f : test::files_under(out_)) {
    if (fs::path(f).extension() != ".csv") continue;
    ++tables;
    const test::Csv t = test::read_csv(out_ + "/" + f);
    ASSERT_FALSE(t.header.empty()) << f;
    for (const std::string& h : t.header) EXPECT_FALSE(h.empty()) << f << ": a column has no name";
    // The tiny campaign's mode 0 is tracked at one stress only, so its collapse has no points;
    // collapse.csv says why.
    if (f != "collapse_points.csv") {
      EXPECT_FALSE(t.rows.empty()) << f << " has no rows";
    }
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      ASSERT_EQ(t.rows[r].size(), t.header.size()) << f << " row " << r;
      for (std::size_t k = 0; k < t.header.size(); ++k)
        EXPECT_FALSE(t.rows[r][k].empty()) << f << " row " << r << " column " << t.header[k];
    }
  }
  // samples, moduli, power laws, cycles, steps, peaks, modes, softening, collapse and its points,
  // layer statistics, the two mode-shape profiles, the resonance modulus, and one spectra/ file
  // per sweep (2 stresses x 3 amplitudes).
  EXPECT_EQ(tables, 14 + 6);
  const test::Csv collapse = test::read_csv(out_ + "/collapse.csv");
  ASSERT_EQ(collapse.rows.size(), 1u);
  EXPECT_NE(collapse.rows[0][collapse.column("note")].find("two or more stresses"),
            std::string::npos);
  EXPECT_EQ(test::read_csv(out_ + "/collapse_points.csv").header,
            (std::vector<std::string>{"seed", "friction", "axis"}));
}

TEST_F(Export, ModuliCarryBothShearReadings) {
  // The default reads Eq. (7)'s strain as an engineering shear strain (G = slope); the printed
  // reading (G = slope / 2) is exported beside it.
  const test::Csv t = test::read_csv(out_ + "/moduli_vs_stress.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& row : t.rows) {
    const double g = std::stod(row.at(t.column("shear_modulus_Pa")));
    const double g_other = std::stod(row.at(t.column("shear_modulus_other_shear_reading_Pa")));
    const double k = std::stod(row.at(t.column("bulk_Pa")));
    const double k_other = std::stod(row.at(t.column("bulk_other_shear_reading_Pa")));
    EXPECT_NEAR(g_other, 0.5 * g, 1e-9 * g);
    // K = M - 4G/3 with one M: halving G raises K by 2G/3.
    EXPECT_NEAR(k_other - k, 2.0 * g / 3.0, 1e-6 * k);
  }
}

TEST_F(Export, SamplesCarryHeightMassAndWallStresses) {
  const test::Csv t = test::read_csv(out_ + "/samples.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const char* name : {"seed", "stress_Pa", "height_m", "mass_kg", "stress_bottom_Pa",
                           "stress_top_Pa", "packing_fraction", "coordination"}) {
    const std::size_t k = t.column(name);
    ASSERT_LT(k, t.header.size()) << "samples.csv has no column " << name;
    for (const auto& row : t.rows) {
      EXPECT_NE(row[k], "nan") << name;
      EXPECT_GT(std::stod(row[k]), 0.0) << name;
    }
  }
  // The servo holds the confining stress: the top wall reads it within a few percent.
  for (const auto& row : t.rows)
    EXPECT_NEAR(std::stod(row[t.column("stress_top_Pa")]) / std::stod(row[t.column("stress_Pa")]),
                1.0, 0.1);
}

TEST_F(Export, StepsAreOneLongTableWithTheirCoordinates) {
  const test::Csv steps = test::read_csv(out_ + "/steps.csv");
  for (const char* name : {"sweep", "seed", "stress_Pa", "amplitude_m", "friction", "omega_rad_s",
                           "local_strain", "drive_strain", "coordination", "slipping_ratio",
                           "kinetic_energy_J", "mean_height_m", "layer_mass_kg"})
    EXPECT_LT(steps.column(name), steps.header.size()) << "steps.csv has no column " << name;
  // One row per AC step: 2 stresses x 3 amplitudes x 6 frequencies.
  EXPECT_EQ(steps.rows.size(), 36u);
  std::set<std::string> stresses, amplitudes;
  for (const auto& row : steps.rows) {
    stresses.insert(row[steps.column("stress_Pa")]);
    amplitudes.insert(row[steps.column("amplitude_m")]);
    EXPECT_EQ(row[steps.column("friction")], "0.22");
    // eps_drive = A / <l_y>, from two different records of the same step.
    EXPECT_NEAR(std::stod(row[steps.column("drive_strain")]) *
                    std::stod(row[steps.column("mean_height_m")]) /
                    std::stod(row[steps.column("amplitude_m")]),
                1.0, 1e-12);
  }
  EXPECT_EQ(stresses, (std::set<std::string>{"1e+05", "4e+05"}));  // shortest exact form
  EXPECT_EQ(amplitudes.size(), 3u);
  // Each per-sweep file holds exactly that sweep's rows of the long table.
  std::size_t rows = 0;
  for (const auto& e : fs::directory_iterator(out_ + "/spectra")) {
    const test::Csv s = test::read_csv(e.path().string());
    EXPECT_EQ(s.header, steps.header);
    for (const auto& row : s.rows)
      EXPECT_NE(std::find(steps.rows.begin(), steps.rows.end(), row), steps.rows.end());
    rows += s.rows.size();
  }
  EXPECT_EQ(rows, steps.rows.size());
}

void expect_provenance(const json& p) {
  EXPECT_EQ(p.at("program"), "grainsweep");
  EXPECT_FALSE(p.at("version").get<std::string>().empty());
  const std::string commit = p.at("git_commit");
  EXPECT_TRUE(commit == "unknown" || commit.size() == 40) << commit;
  EXPECT_TRUE(p.at("git_dirty").is_boolean());
  EXPECT_FALSE(p.at("build_type").get<std::string>().empty());
  EXPECT_TRUE(std::set<std::string>({"scalar", "avx2", "avx512"}).count(p.at("instruction_set")));
}

TEST_F(Export, ManifestsAndSummaryRecordProvenance) {
  const json summary = json::parse(test::read_file(out_ + "/summary.json"));
  expect_provenance(summary.at("provenance").at("exported_by"));
  // The cache outlives a build, so its entries may come from several commits: computed_by lists
  // each distinct build once.
  const json& computed = summary.at("provenance").at("computed_by");
  ASSERT_FALSE(computed.empty());
  for (const json& p : computed) expect_provenance(p);
  int manifests = 0;
  for (const auto& e : fs::recursive_directory_iterator(campaign_.cache + "/entries"))
    if (e.path().filename() == "manifest.json") {
      const json p = json::parse(test::read_file(e.path().string())).at("provenance");
      expect_provenance(p);
      ++manifests;
    }
  EXPECT_GT(manifests, 20);
  // What the figure captions name.
  const json& c = summary.at("campaign");
  EXPECT_EQ(c.at("samples").at("beads"), 100);
  EXPECT_EQ(c.at("sweeps").at(0).at("frequencies"), 6);
}

TEST(Version, NamesTheCommitTheBuildAndTheKernel) {
  const std::string log = test::fresh_dir("version") + "/log.txt";
  ASSERT_EQ(test::run_grainsweep({"--version"}, log), 0);
  const std::string text = test::read_file(log);
  EXPECT_NE(text.find("grainsweep 0."), std::string::npos) << text;
  EXPECT_NE(text.find("commit "), std::string::npos) << text;
  EXPECT_NE(text.find("build "), std::string::npos) << text;
  EXPECT_NE(text.find("pair kernel "), std::string::npos) << text;
}

}  // namespace
}  // namespace gs::pipeline
