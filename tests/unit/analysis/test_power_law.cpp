#include <gtest/gtest.h>

#include <cmath>

#include "analysis/power_law.hpp"
#include "analysis/student_t.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::Gaussian;

std::vector<double> stresses() {
  // The paper's 10 log-spaced loading stresses from 10 kPa to 1438 kPa.
  std::vector<double> s;
  for (int i = 0; i < 10; ++i) s.push_back(1e4 * std::pow(143.8, i / 9.0));
  return s;
}

TEST(StudentT, QuantilesMatchTables) {
  // Two-sided 95 % and 99 % critical values from standard tables.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.30265273, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 8), 2.30600414, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.995, 10), 3.16927267, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.95996398, 1e-6);  // → normal
  EXPECT_NEAR(student_t_quantile(0.025, 8), -2.30600414, 1e-7);
  EXPECT_EQ(student_t_quantile(0.5, 3), 0.0);
  EXPECT_THROW(student_t_quantile(1.0, 3), InputError);
  EXPECT_THROW(student_t_quantile(0.9, 0), InputError);
}

TEST(PowerLaw, ExactPowerLawsOfThePaper) {
  // K ∝ σ^0.379 and G ∝ σ^0.233 ("Bulk moduli").
  const auto s = stresses();
  for (double a : {0.379, 0.233, 1.0 / 3.0}) {
    std::vector<double> y;
    for (double x : s) y.push_back(2.7e6 * std::pow(x, a));
    const PowerLawFit f = fit_power_law(s, y);
    EXPECT_NEAR(f.exponent, a, 1e-12);
    EXPECT_NEAR(f.prefactor, 2.7e6, 1e-8 * 2.7e6);
    EXPECT_LT(f.exponent_high - f.exponent_low, 1e-10);
    EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
    EXPECT_EQ(f.samples, 10u);
  }
}

TEST(PowerLaw, ConfidenceIntervalHasItsNominalCoverage) {
  // 5 % log-normal scatter, 10 points: the 95 % interval should contain the true exponent in
  // 95 % of 2000 independent data sets (binomial 1σ = 0.5 %).
  const auto s = stresses();
  const double a = 0.379;
  int inside = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    Gaussian g(11, static_cast<std::uint64_t>(t));
    std::vector<double> y;
    for (double x : s) y.push_back(1e6 * std::pow(x, a) * std::exp(0.05 * g()));
    const PowerLawFit f = fit_power_law(s, y);
    if (f.exponent_low <= a && a <= f.exponent_high) ++inside;
  }
  EXPECT_NEAR(static_cast<double>(inside) / trials, 0.95, 0.02);
}

TEST(PowerLaw, StandardErrorFromTheClosedForm) {
  // Residuals ±δ alternating around an exact law: stderr = sqrt(Σr²/(n−2)/Σ(ln x − mean)²),
  // the residual being orthogonal to ln x only approximately, so compare loosely.
  const std::vector<double> x{1, 2, 4, 8, 16, 32};
  std::vector<double> y;
  for (std::size_t i = 0; i < x.size(); ++i)
    y.push_back(std::pow(x[i], 0.5) * (i % 2 ? 1.01 : 0.99));
  const PowerLawFit f = fit_power_law(x, y);
  EXPECT_NEAR(f.exponent, 0.5, 0.01);
  EXPECT_GT(f.exponent_stderr, 0.0);
  const double t4 = 2.77644511;  // t_{0.975, 4} from tables
  EXPECT_NEAR(f.exponent_high - f.exponent, t4 * f.exponent_stderr, 1e-6);
}

TEST(PowerLaw, RejectsBadInput) {
  std::vector<double> x{1, 2}, y{1, 2};
  EXPECT_THROW(fit_power_law(x, y), InputError);
  std::vector<double> x3{1, 2, 3}, yneg{1, -2, 3}, xs{2, 2, 2}, y3{1, 2, 3};
  EXPECT_THROW(fit_power_law(x3, yneg), InputError);
  EXPECT_THROW(fit_power_law(xs, y3), InputError);
  EXPECT_THROW(fit_power_law(x3, y3, 1.0), InputError);
  EXPECT_THROW(fit_power_law(x3, x), InputError);
}

}  // namespace
}  // namespace gs::analysis
