#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/softening.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

// ω = ω0 for x ≤ xc and ω0(1 − k ln(x/xc)) above: the 1 % onset is at x* = xc·exp(0.01/k).
struct KinkedCurve {
  double w0 = 1.5e5, xc = 1e-5, k = 0.004;
  double operator()(double x) const { return x <= xc ? w0 : w0 * (1 - k * std::log(x / xc)); }
};

TEST(Softening, LogInterpolatedOnsetOfAKinkedCurveIsExact) {
  const KinkedCurve c;
  std::vector<double> x, w;
  for (int i = 0; i < 16; ++i) {
    x.push_back(1e-7 * std::pow(10.0, i * 0.25));  // 1e-7 … 5.6e-4, four per decade
    w.push_back(c(x.back()));
  }
  const SofteningOnset s = softening_onset(x, w);
  ASSERT_TRUE(s.onset.has_value()) << s.note;
  EXPECT_NEAR(s.plateau_omega, c.w0, 1e-9);
  EXPECT_NEAR(s.threshold_omega, 0.99 * c.w0, 1e-9);
  // x* = 1e-5·e^2.5 = 1.218e-4 is bracketed by grid points both past the kink, where ω is
  // linear in ln x, so log interpolation is exact.
  const double expected = c.xc * std::exp(0.01 / c.k);
  EXPECT_NEAR(*s.onset, expected, 1e-12 * expected);
  EXPECT_LT(x[s.bracket_index - 1], expected);
  EXPECT_GT(x[s.bracket_index], expected);
}

TEST(Softening, LinearInterpolationOption) {
  // ω = 100 − x on x = 1..10, plateau from the first point alone: 5 % drop at x = 6.
  std::vector<double> x, w;
  for (int i = 1; i <= 10; ++i) {
    x.push_back(i);
    w.push_back(i == 1 ? 99.0 : 100.0 - i);
  }
  SofteningOptions o;
  o.plateau_points = 1;
  o.drop_fraction = 0.05;
  o.log_interpolation = false;
  const SofteningOnset s = softening_onset(x, w, o);
  ASSERT_TRUE(s.onset.has_value());
  // Threshold 0.95·99 = 94.05, crossed between x = 5 (95) and x = 6 (94) at x = 5.95.
  EXPECT_NEAR(*s.onset, 5.95, 1e-12);
}

TEST(Softening, NoDropGivesAnExplicitNoOnset) {
  std::vector<double> x{1e-6, 1e-5, 1e-4, 1e-3}, w{1e5, 1e5, 0.995e5, 0.992e5};
  const SofteningOnset s = softening_onset(x, w);
  EXPECT_FALSE(s.onset.has_value());
  EXPECT_NE(s.note.find("No softening onset"), std::string::npos) << s.note;
}

TEST(Softening, FromATrackedModeOnEitherAxis) {
  TrackedMode m;
  m.drive_strain = {1e-6, 2e-6, 4e-6, 8e-6, 16e-6};
  m.peak_height = {1e-5, 2e-5, 4e-5, 7e-5, 9e-5};
  m.omega = {1e5, 1e5, 1e5, 0.98e5, 0.95e5};
  SofteningOptions o;
  o.log_interpolation = false;
  // 1 % threshold 0.99e5, half way from 1e5 to 0.98e5.
  EXPECT_NEAR(*softening_onset(m, StrainAxis::DriveStrain, o).onset, 6e-6, 1e-18);
  EXPECT_NEAR(*softening_onset(m, StrainAxis::LocalStrain, o).onset, 5.5e-5, 1e-18);
}

TEST(Softening, RejectsBadInput) {
  std::vector<double> x{1, 2, 3, 4}, w{100, 90, 80, 70};
  EXPECT_THROW(softening_onset(x, w), InputError);  // plateau already drops by 10 %
  std::vector<double> w2{100, 100, 100, 70};
  SofteningOptions o;
  o.drop_fraction = 0.0;
  EXPECT_THROW(softening_onset(x, w2, o), InputError);
  o.drop_fraction = 1.0;
  EXPECT_THROW(softening_onset(x, w2, o), InputError);
  o = {};
  o.plateau_points = 4;  // nothing left after the plateau
  EXPECT_THROW(softening_onset(x, w2, o), InputError);
  std::vector<double> xn{1, 2, std::numeric_limits<double>::quiet_NaN(), 4};
  EXPECT_THROW(softening_onset(xn, w2), InputError);
  std::vector<double> x0{0, 1, 2, 3};
  EXPECT_THROW(softening_onset(x0, w2), InputError);  // ln 0
  std::vector<double> w3{100, 100, 100};
  EXPECT_THROW(softening_onset(x, w3), InputError);
}

}  // namespace
}  // namespace gs::analysis
