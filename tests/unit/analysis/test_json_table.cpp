#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/columns.hpp"
#include "analysis/json.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

using nlohmann::json;

TEST(Table, NamedColumnsOfEqualLength) {
  ColumnTable t;
  t.add_column("omega", {1.0, 2.0});
  t.add_column("eps", {3.0, 4.0});
  t.add_column("y", {5.0, 6.0}, "m");
  EXPECT_EQ(t.units, (std::vector<std::string>{"", "", "m"}));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.cols(), 3u);
  EXPECT_EQ(t.column("eps"), (std::vector<double>{3.0, 4.0}));
  EXPECT_THROW(t.column("phase"), InputError);
  EXPECT_THROW(t.add_column("x", {1.0}), std::logic_error);           // wrong length
  EXPECT_THROW(t.add_column("omega", {1.0, 2.0}), std::logic_error);  // duplicate
}

TEST(Json, SineFitAndOscillationRoundTripTheirNumbers) {
  SineFit f;
  f.omega = 1e5;
  f.amplitude = 3e-6;
  f.phase = 0.5;
  f.harmonic_amplitudes = {3e-6, 1e-7};
  f.harmonic_phases = {0.5, -1.0};
  f.samples = 2975;
  const json j = f;
  EXPECT_EQ(j["amplitude"], 3e-6);
  EXPECT_EQ(j["harmonic_amplitudes"][1], 1e-7);
  EXPECT_EQ(j["samples"], 2975);
  OscillationFit o;
  o.fit = f;
  o.amplitude = f.amplitude;
  EXPECT_EQ(json(o)["fit"]["phase"], 0.5);
  const ColumnTable t = to_table(o);
  EXPECT_EQ(t.rows(), 1u);
  EXPECT_EQ(t.column("fit_amplitude_2")[0], 1e-7);
}

TEST(Json, NonFiniteAndMissingBecomeNull) {
  Peak p;
  p.omega = 1.2e5;
  p.omega_uncertainty = std::numeric_limits<double>::quiet_NaN();
  const json j = p;
  EXPECT_TRUE(j["half_power_width"].is_null());
  EXPECT_TRUE(j["q_factor"].is_null());
  EXPECT_TRUE(j["omega_uncertainty"].is_null());
  EXPECT_EQ(j["omega"], 1.2e5);
  PeakSearch s;
  s.peaks = {p};
  const ColumnTable t = to_table(s);
  EXPECT_TRUE(std::isnan(t.column("q_factor")[0]));
  EXPECT_TRUE(json(s)["no_peak_reason"].is_null());
  // The whole document must serialise (nlohmann writes NaN as null).
  EXPECT_NO_THROW((void)json(s).dump());
}

TEST(Json, APeakHasTheSameFieldsAsJsonAndAsTableColumns) {
  Peak p;
  p.omega = 1.2e5;
  p.grid_index = 7;
  p.refined = true;
  const json j = p;
  PeakSearch s;
  s.peaks = {p, p};
  const ColumnTable t = to_table(s);
  ASSERT_EQ(t.rows(), 2u);
  ASSERT_EQ(t.cols(), j.size());
  for (const std::string& name : t.names) EXPECT_TRUE(j.contains(name)) << name;
  EXPECT_EQ(t.column("grid_index")[1], 7.0);
  EXPECT_EQ(t.column("refined")[0], 1.0);
  EXPECT_EQ(j["refined"], true);
  // No peak: the same columns, no rows, so that a table reader still finds them.
  EXPECT_EQ(to_table(PeakSearch{}).names, t.names);
  EXPECT_EQ(to_table(PeakSearch{}).rows(), 0u);
}

TEST(Json, ASpectrumWritesItsOptionalColumnsOnlyWhenItHasThem) {
  Spectrum s;
  s.omega = {1e5, 2e5};
  s.local_strain = s.phase = s.drive_strain = s.transfer = {1.0, 2.0};
  json j = s;
  ColumnTable t = to_table(s);
  EXPECT_EQ(j.size(), 5u);
  EXPECT_EQ(t.cols(), 5u);
  EXPECT_FALSE(j.contains("coordination"));
  s.coordination = {4.5, 4.6};
  j = s;
  t = to_table(s);
  EXPECT_EQ(j["coordination"][1], 4.6);
  EXPECT_EQ(t.column("coordination")[1], 4.6);
  EXPECT_FALSE(t.has_column("slipping_ratio"));
}

TEST(Table, DimensionalColumnsCarryTheirUnits) {
  const auto unit = [](const ColumnTable& t, const std::string& name) {
    for (std::size_t c = 0; c < t.cols(); ++c)
      if (t.names[c] == name) return t.units[c];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  Spectrum s;
  s.omega = s.local_strain = s.phase = s.drive_strain = s.transfer = s.kinetic_energy = {1.0};
  // Nested results keep their own units under their prefix; a peak table without peaks still
  // states them.
  const ColumnTable spectrum = to_table(s), moduli = to_table(ElasticModuli{}),
                    peaks = to_table(PeakSearch{});
  ASSERT_EQ(spectrum.units.size(), spectrum.cols());
  const struct {
    const ColumnTable& table;
    const char *column, *unit;
  } expected[] = {{spectrum, "omega", "rad s-1"},
                  {spectrum, "phase", "rad"},
                  {spectrum, "kinetic_energy", "J"},
                  {spectrum, "local_strain", ""},
                  {moduli, "bulk", "Pa"},
                  {moduli, "poisson", ""},
                  {moduli, "compression_slope", "Pa"},
                  {moduli, "shear_loop_area", "Pa"},
                  {moduli, "shear_r_squared", ""},
                  {peaks, "half_power_width", "rad s-1"},
                  {peaks, "height", ""}};
  for (const auto& e : expected) EXPECT_EQ(unit(e.table, e.column), e.unit) << e.column;
}

TEST(Json, EnumsAreNamed) {
  TrackedMode m;
  m.fate = ModeFate::Merged;
  m.merged_into = 1;
  m.steps = {0, 1};
  m.drive_strain = {1e-6, 2e-6};
  m.omega = {1e5, 0.99e5};
  m.peak_height = {1e-5, 2e-5};
  ModeTracking tr;
  tr.modes = {m};
  const json j = tr;
  EXPECT_EQ(j["modes"][0]["fate"], "merged");
  EXPECT_EQ(j["modes"][0]["merged_into"], 1);
  const ColumnTable t = to_table(tr);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("fate")[1], 1.0);
  ElasticModuli e;
  e.relation = CompressionRelation::UniaxialStrain;
  EXPECT_EQ(json(e)["relation"], "uniaxial_strain");
  SoundSpeed c;
  c.density_kind = DensityKind::Grain;
  EXPECT_EQ(json(c)["density_kind"], "grain");
}

TEST(Columns, EveryResultHasATable) {
  Spectrum sp;
  sp.omega = {1, 2};
  sp.local_strain = {3, 4};
  sp.phase = {0, 0};
  sp.drive_strain = {1, 1};
  sp.transfer = {3, 4};
  const ColumnTable st = to_table(sp);
  EXPECT_EQ(st.rows(), 2u);
  EXPECT_FALSE(st.has_column("coordination"));
  ModeShape ms;
  ms.y = ms.mean_height = ms.amplitude = ms.phase = ms.signed_amplitude = {1, 2, 3};
  EXPECT_EQ(to_table(ms).rows(), 3u);
  HertzCollapse h;
  h.master_strain = h.master_omega = h.master_count = {1, 2};
  EXPECT_EQ(to_table(h).rows(), 2u);
  EXPECT_TRUE(std::isnan(collapse_summary_table(h).column("quality")[0]));
  EXPECT_EQ(to_table(SofteningOnset{}).column("bracket_index")[0], -1.0);
  EXPECT_EQ(to_table(ElasticModuli{}).rows(), 1u);
  EXPECT_TRUE(to_table(ElasticModuli{}).has_column("shear_slope"));
  EXPECT_EQ(to_table(PowerLawFit{}).rows(), 1u);
  EXPECT_EQ(to_table(SoundSpeed{}).rows(), 1u);
  EXPECT_EQ(json(HertzCollapse{})["quality"], nullptr);
  EXPECT_EQ(json(SofteningOnset{})["onset"], nullptr);
  EXPECT_EQ(json(PowerLawFit{})["confidence"], 0.95);
  EXPECT_EQ(json(CycleFit{})["slope_strain_rising"], nullptr);
  EXPECT_EQ(json(sp).count("kinetic_energy"), 0u);
}

}  // namespace
}  // namespace gs::analysis
