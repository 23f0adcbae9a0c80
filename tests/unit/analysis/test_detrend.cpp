#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/detrend.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::kPi;

// A sinusoid with a period of exactly m samples (plus its 2nd harmonic) on a linear drift.
std::vector<double> drift_plus_sine(std::size_t n, std::size_t m, double a, double b, double amp) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ph = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(m);
    x[i] = a + b * static_cast<double>(i) + amp * std::sin(ph + 0.3) + 0.2 * amp * std::cos(2 * ph);
  }
  return x;
}

class MovingAverageWindow : public ::testing::TestWithParam<std::size_t> {};

TEST_P(MovingAverageWindow, RemovesLinearDriftAndKeepsOscillationExactly) {
  const std::size_t m = GetParam();
  const std::size_t n = 20 * m + 7;
  const double a = 2.4e-3, b = -3e-9, amp = 1e-8;
  const auto x = drift_plus_sine(n, m, a, b, amp);
  const DetrendResult d = detrend_moving_average(x, m);
  const std::size_t h = m / 2;
  ASSERT_EQ(d.first_index, h);
  ASSERT_EQ(d.residual.size(), n - 2 * h);
  for (std::size_t k = 0; k < d.residual.size(); ++k) {
    const std::size_t i = k + h;
    const double drift = a + b * static_cast<double>(i);
    EXPECT_NEAR(d.trend[k], drift, 1e-17) << "sample " << i;
    EXPECT_NEAR(d.residual[k], x[i] - drift, 1e-17) << "sample " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(OddAndEven, MovingAverageWindow, ::testing::Values(25, 50, 7, 4));

TEST(MovingAverage, LinearExtrapolationKeepsEveryFirstAndLastSample) {
  const std::size_t m = 50, n = 10 * m;
  const double a = 1.0, b = 0.01, amp = 0.5;
  const auto x = drift_plus_sine(n, m, a, b, amp);
  const DetrendResult d = detrend_moving_average(x, m, EdgeMode::LinearExtrapolate);
  ASSERT_EQ(d.first_index, 0u);
  ASSERT_EQ(d.trend.size(), n);
  // A linear trend extended linearly is still exact at the edges.
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, std::size_t{24}, n - 25, n - 1}) {
    EXPECT_NEAR(d.trend[i], a + b * static_cast<double>(i), 1e-12) << "sample " << i;
  }
}

TEST(MovingAverage, SlowCurvatureLeavesOnlyASmallBias) {
  // x = t² (t in periods) has MA trend t² + (m² − 1)/(12 m²)·... : for the 2×m window the bias
  // is Σ w_k k² / m² = (m² + 2)/(12 m²) periods², a constant the sine fit absorbs as offset.
  const std::size_t m = 50, n = 400;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / m;
    x[i] = t * t;
  }
  const DetrendResult d = detrend_moving_average(x, m);
  const double bias = (static_cast<double>(m * m) + 2.0) / (12.0 * m * m);
  for (std::size_t k = 0; k < d.residual.size(); ++k) {
    EXPECT_NEAR(d.residual[k], -bias, 1e-12);
  }
}

TEST(MovingAverage, RejectsBadInput) {
  std::vector<double> x(10, 1.0);
  EXPECT_THROW(detrend_moving_average(x, 1), InputError);
  EXPECT_THROW(detrend_moving_average(x, 10), InputError);  // needs window + 1 samples
  x[3] = std::numeric_limits<double>::quiet_NaN();
  try {
    detrend_moving_average(x, 4);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[3]"), std::string::npos) << e.what();
  }
}

TEST(PolynomialDetrend, RecoversAKnownPolynomialInScaledTime) {
  // p(t) = 1 + 2t + 3t² on t ∈ [0, 2]: with u = t − 1, p = 6 + 8u + 3u².
  std::vector<double> t, x;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(0.01 * i);
    x.push_back(1.0 + 2.0 * t.back() + 3.0 * t.back() * t.back());
  }
  const auto d = detrend_polynomial(t, x, 3);
  EXPECT_NEAR(d.t_mid, 1.0, 1e-15);
  EXPECT_NEAR(d.t_half, 1.0, 1e-15);
  ASSERT_EQ(d.coefficients.size(), 4u);
  EXPECT_NEAR(d.coefficients[0], 6.0, 1e-12);
  EXPECT_NEAR(d.coefficients[1], 8.0, 1e-12);
  EXPECT_NEAR(d.coefficients[2], 3.0, 1e-12);
  EXPECT_NEAR(d.coefficients[3], 0.0, 1e-12);
  for (double r : d.residual) EXPECT_NEAR(r, 0.0, 1e-12);
}

TEST(PolynomialDetrend, RemovesTheDriftAndOnlyTheSineProjection) {
  // Over t ∈ [0, 40) periods sin(2πt) = sin(40πu), u = (t − 20)/20, is odd in u, so its
  // least-squares projection on {1, u, u²} is c₁u with c₁ = ⟨u sin⟩/⟨u²⟩ = −3/(40π) (continuum
  // limit): the residual is the sine minus that line, and the quadratic drift is gone.
  std::vector<double> t, x;
  const double w = 2.0 * kPi;
  for (int i = 0; i <= 2000; ++i) {
    t.push_back(i / 50.0);
    x.push_back(5.0 - 0.1 * t.back() + 0.002 * t.back() * t.back() + std::sin(w * t.back()));
  }
  const auto d = detrend_polynomial(t, x, 2);
  const double c1 = -3.0 / (40.0 * kPi);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double u = (t[i] - 20.0) / 20.0;
    EXPECT_NEAR(d.residual[i], std::sin(w * t[i]) - c1 * u, 1e-3) << "t = " << t[i];
  }
}

TEST(PolynomialDetrend, RejectsBadInput) {
  std::vector<double> t{0, 1, 2}, x{1, 2, 3};
  EXPECT_THROW(detrend_polynomial(t, x, -1), InputError);
  EXPECT_THROW(detrend_polynomial(t, x, 11), InputError);
  EXPECT_THROW(detrend_polynomial(t, x, 2), InputError);  // 3 samples, 3 coefficients
  std::vector<double> t2{0, 1, 1}, x2{1, 2, 3};
  EXPECT_THROW(detrend_polynomial(t2, x2, 1), InputError);
  std::vector<double> x3{1, 2};
  EXPECT_THROW(detrend_polynomial(t, x3, 0), InputError);
}

}  // namespace
}  // namespace gs::analysis
