#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "analysis/hertz_scaling.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

// The paper's ten loading stresses, log-spaced from 10 kPa to 1438 kPa (five of them).
const std::vector<double> kStresses = {1e4, 3.5e4, 1.2e5, 4.2e5, 1.438e6};

// ω(ε; σ) = ω_ref (σ/σ_ref)^α · g(ε (σ_ref/σ)^β), with a master curve g that is flat at small
// strain and softens above u0: the family collapses exactly under exponents (α, β).
std::vector<ResonanceCurve> family(double alpha, double beta, double sref = 1e5) {
  auto g = [](double u) { return 1.0 / std::pow(1.0 + u / 2e-5, 0.08); };
  std::vector<ResonanceCurve> cs;
  for (double s : kStresses) {
    ResonanceCurve c;
    c.stress = s;
    for (int i = 0; i < 40; ++i) {
      const double eps = 1e-6 * std::pow(10.0, 3.0 * i / 39.0);  // 1e-6 … 1e-3
      c.strain.push_back(eps);
      c.omega.push_back(1.5e5 * std::pow(s / sref, alpha) * g(eps * std::pow(sref / s, beta)));
    }
    cs.push_back(c);
  }
  return cs;
}

TEST(HertzScaling, ExactFamilyCollapsesToNearZero) {
  const HertzCollapse h = collapse_hertz(family(1.0 / 6.0, 2.0 / 3.0));
  ASSERT_TRUE(h.quality.has_value()) << h.note;
  // Only linear interpolation between 13-per-decade samples of a smooth curve remains.
  EXPECT_LT(h.spread_scaled, 1e-4);
  EXPECT_GT(*h.spread_unscaled, 0.1);  // ω differs by (σ ratio)^(1/6) ≈ 2.3 across the family
  EXPECT_LT(*h.quality, 1e-3);
  EXPECT_GT(h.overlap_points_scaled, 50u);
}

TEST(HertzScaling, PowerLawMasterCurveCollapsesToRounding) {
  // A master curve that is a straight line in ln–ln is interpolated exactly.
  std::vector<ResonanceCurve> cs;
  for (double s : kStresses) {
    ResonanceCurve c{s, {}, {}};
    for (int i = 0; i < 10; ++i) {
      const double eps = 1e-6 * std::pow(3.0, i);
      c.strain.push_back(eps);
      c.omega.push_back(std::pow(s, 1.0 / 6.0) * std::pow(eps / std::pow(s, 2.0 / 3.0), -0.02));
    }
    cs.push_back(c);
  }
  const HertzCollapse h = collapse_hertz(cs);
  EXPECT_LT(h.spread_scaled, 1e-13);
  EXPECT_LT(*h.quality, 1e-11);
}

TEST(HertzScaling, WrongExponentsDoNotCollapse) {
  // Built with ω ∝ σ^(1/3), analysed with the Hertz 1/6: a residual σ^(1/6) spread remains.
  const HertzCollapse h = collapse_hertz(family(1.0 / 3.0, 2.0 / 3.0));
  ASSERT_TRUE(h.quality.has_value());
  EXPECT_GT(h.spread_scaled, 0.1);
  EXPECT_GT(*h.quality, 0.3);
  // And the same data under their own exponents do collapse: the exponents are parameters.
  HertzScalingOptions own;
  own.omega_exponent = 1.0 / 3.0;
  EXPECT_LT(*collapse_hertz(family(1.0 / 3.0, 2.0 / 3.0), own).quality, 1e-3);
}

TEST(HertzScaling, StrainExponentMatters) {
  // Right frequency exponent, no strain scaling in the data: softening onsets do not line up.
  const HertzCollapse h = collapse_hertz(family(1.0 / 6.0, 0.0));
  EXPECT_GT(*h.quality, 100 * *collapse_hertz(family(1.0 / 6.0, 2.0 / 3.0)).quality);
}

TEST(HertzScaling, MasterCurveFollowsTheGeneratingFunction) {
  const double sref = 1e5;
  const HertzCollapse h = collapse_hertz(family(1.0 / 6.0, 2.0 / 3.0, sref));
  ASSERT_EQ(h.master_strain.size(), 64u);
  for (std::size_t i = 0; i < h.master_strain.size(); ++i) {
    ASSERT_GE(h.master_count[i], 1.0);
    const double g = 1.0 / std::pow(1.0 + h.master_strain[i] / 2e-5, 0.08);
    EXPECT_NEAR(h.master_omega[i], 1.5e5 * g, 1e-4 * 1.5e5);
  }
  EXPECT_EQ(h.scaled.size(), kStresses.size());
}

TEST(HertzScaling, UnscaledCurvesWithoutOverlapGiveNoRatio) {
  // Each curve's strains sit where its scaled strains overlap the others', but the raw strain
  // ranges are disjoint: spread_scaled exists, the ratio does not.
  std::vector<ResonanceCurve> cs;
  for (double s : {1e4, 1e6}) {
    ResonanceCurve c{s, {}, {}};
    for (int i = 0; i < 6; ++i) {  // u spans 7.6×, less than the 21.5× shift between curves
      const double u = 1e-6 * std::pow(1.5, i);
      c.strain.push_back(u * std::pow(s / 1e5, 2.0 / 3.0));
      c.omega.push_back(std::pow(s, 1.0 / 6.0));
    }
    cs.push_back(c);
  }
  const HertzCollapse h = collapse_hertz(cs);
  EXPECT_NEAR(h.spread_scaled, 0.0, 1e-12);
  EXPECT_FALSE(h.quality.has_value());
  EXPECT_FALSE(h.note.empty());
}

TEST(HertzScaling, RejectsBadInput) {
  auto cs = family(1.0 / 6.0, 2.0 / 3.0);
  EXPECT_THROW(collapse_hertz(std::span(cs).first(1)), InputError);
  auto bad = cs;
  bad[2].omega[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(collapse_hertz(bad), InputError);
  bad = cs;
  bad[1].strain[3] = bad[1].strain[4];
  EXPECT_THROW(collapse_hertz(bad), InputError);
  bad = cs;
  bad[0].stress = 0.0;
  EXPECT_THROW(collapse_hertz(bad), InputError);
  bad = cs;
  bad[0].omega.pop_back();
  EXPECT_THROW(collapse_hertz(bad), InputError);
  // Scaled strain ranges that do not overlap at all.
  std::vector<ResonanceCurve> apart = {{1e4, {1e-6, 2e-6}, {1e5, 1e5}},
                                       {1e6, {1e-6, 2e-6}, {2e5, 2e5}}};
  EXPECT_THROW(collapse_hertz(apart), InputError);
}

}  // namespace
}  // namespace gs::analysis
