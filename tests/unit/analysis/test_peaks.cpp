#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "analysis/peaks.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::Gaussian;
using testing::oscillator;
using testing::oscillator_half_power_width;
using testing::oscillator_peak;
using testing::paper_grid;

constexpr double kStep = 190.0;  // the paper's grid step, rad/s

std::vector<double> sample(const std::vector<double>& w, const std::function<double(double)>& f) {
  std::vector<double> y;
  for (double x : w) y.push_back(f(x));
  return y;
}

/// Golden-section maximum of f on [a, b]: an independent reference for a sum of responses.
double argmax(const std::function<double(double)>& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  for (int i = 0; i < 200; ++i) {
    if (f(c) > f(d)) {
      b = d;
    } else {
      a = c;
    }
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  return 0.5 * (a + b);
}

struct Case {
  double q;
  double frac;  // where the true peak falls between grid points
};

class SingleResonance : public ::testing::TestWithParam<Case> {};

TEST_P(SingleResonance, CubicRefinementBeatsTheGridAndWidthGivesQ) {
  const auto [q, frac] = GetParam();
  const double w0 = 1.2e5 + frac * kStep;
  const auto w = paper_grid(2.5e5);
  const auto y = sample(w, [&](double x) { return 1e-6 * oscillator(x, w0, q); });
  const PeakSearch r = find_peaks(w, y);
  ASSERT_EQ(r.peaks.size(), 1u) << r.no_peak_reason;
  const Peak& p = r.peaks[0];
  const double wr = oscillator_peak(w0, q);
  const double q_true = wr / oscillator_half_power_width(w0, q);
  EXPECT_TRUE(p.refined);
  EXPECT_LT(std::abs(p.omega - wr), 0.1 * kStep);
  EXPECT_LT(std::abs(p.omega - wr), 1e-3 * wr);
  // The reported uncertainty is the cubic's model error and should not understate it badly.
  EXPECT_LT(std::abs(p.omega - wr), 3.0 * p.omega_uncertainty + 0.01 * kStep);
  EXPECT_NEAR(p.height, 1e-6 * oscillator(wr, w0, q), 5e-3 * p.height);
  ASSERT_TRUE(p.q_factor.has_value());
  EXPECT_NEAR(*p.q_factor, q_true, (q >= 100 ? 0.03 : 0.02) * q_true);
}

INSTANTIATE_TEST_SUITE_P(QAndGridOffset, SingleResonance,
                         ::testing::Values(Case{5, 0.0}, Case{5, 0.37}, Case{10, 0.5},
                                           Case{10, 0.9}, Case{25, 0.13}, Case{25, 0.77},
                                           Case{50, 0.25}, Case{50, 0.6}, Case{100, 0.45}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return "Q" + std::to_string(static_cast<int>(info.param.q)) + "_at" +
                                  std::to_string(static_cast<int>(info.param.frac * 100)) + "pct";
                         });

TEST(Peaks, SumOfOscillatorsBelowOmegaMax) {
  // Two modes below the paper's 2.5e5 rad/s cut-off and one above it, which must be ignored.
  auto f = [](double x) {
    return 1e-6 * oscillator(x, 6.1e4, 20) + 0.6e-6 * oscillator(x, 1.47e5, 30) +
           2e-6 * oscillator(x, 3.1e5, 30);
  };
  const auto w = paper_grid(6.2e5);
  PeakOptions o;
  o.omega_max = 2.5e5;
  const PeakSearch r = find_peaks(w, sample(w, f), o);
  ASSERT_EQ(r.peaks.size(), 2u) << r.no_peak_reason;
  const double ref1 = argmax(f, 5.5e4, 6.5e4), ref2 = argmax(f, 1.4e5, 1.55e5);
  EXPECT_LT(std::abs(r.peaks[0].omega - ref1), 0.1 * kStep);
  EXPECT_LT(std::abs(r.peaks[1].omega - ref2), 0.1 * kStep);
  for (const Peak& p : r.peaks) EXPECT_LT(p.omega, 2.5e5);
}

TEST(Peaks, LorentzianClosedForm) {
  // y = H/(1 + ((ω − ω0)/γ)²): as an amplitude, half power (H/√2) at |ω − ω0| = γ√(√2 − 1);
  // as a power, half power (H/2) at |ω − ω0| = γ.
  const double w0 = 9.0123e4, gamma = 3e3, height = 2.5;
  const auto w = paper_grid(2e5);
  const auto y =
      sample(w, [&](double x) { return height / (1 + (x - w0) * (x - w0) / (gamma * gamma)); });
  PeakSearch r = find_peaks(w, y);
  ASSERT_EQ(r.peaks.size(), 1u);
  EXPECT_LT(std::abs(r.peaks[0].omega - w0), 0.05 * kStep);
  EXPECT_NEAR(r.peaks[0].height, height, 1e-3 * height);
  EXPECT_NEAR(*r.peaks[0].half_power_width, 2 * gamma * std::sqrt(std::sqrt(2.0) - 1),
              0.01 * gamma);
  PeakOptions power;
  power.power_spectrum = true;
  r = find_peaks(w, y, power);
  EXPECT_NEAR(*r.peaks[0].half_power_width, 2 * gamma, 0.01 * gamma);
  EXPECT_NEAR(*r.peaks[0].q_factor, w0 / (2 * gamma), 0.01 * w0 / (2 * gamma));
}

TEST(Peaks, NoiseDoesNotCreatePeaksAndErrorBarsCoverTheTruth) {
  auto f = [](double x) {
    return 1e-6 * oscillator(x, 6.1e4, 15) + 0.6e-6 * oscillator(x, 1.47e5, 20);
  };
  const auto w = paper_grid(2.5e5);
  const double ref1 = argmax(f, 5.5e4, 6.5e4), ref2 = argmax(f, 1.4e5, 1.55e5);
  int covered = 0, total = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Gaussian g(seed);
    // 0.2 % of the first peak's height as white noise on every point.
    const auto y = sample(w, [&](double x) { return f(x) + 0.002 * 15e-6 * g(); });
    const PeakSearch r = find_peaks(w, y);
    ASSERT_EQ(r.peaks.size(), 2u) << "seed " << seed;
    const double refs[] = {ref1, ref2};
    for (int k = 0; k < 2; ++k) {
      const Peak& p = r.peaks[k];
      EXPECT_LT(std::abs(p.omega - refs[k]), 1e-3 * refs[k]) << "seed " << seed;
      ++total;
      if (std::abs(p.omega - refs[k]) < 3 * p.omega_uncertainty) ++covered;
    }
  }
  EXPECT_GE(covered, total * 8 / 10);  // 3σ should cover nearly all; allow model error
}

TEST(Peaks, CloseModesWithoutHalfPowerValleyLeaveTheWidthUnresolved) {
  // Two Lorentzians 2.5 half-widths apart: the valley between them stays above the smaller
  // peak's half-power level, so its width is not claimed, while the larger one's is.
  auto f = [](double x) {
    const double a = (x - 1.0e5) / 1e3, b = (x - 1.025e5) / 1e3;
    return 1.0 / (1 + a * a) + 0.8 / (1 + b * b);
  };
  std::vector<double> w;
  for (double x = 9e4; x < 1.15e5; x += 50) w.push_back(x);
  const auto y = sample(w, f);
  PeakSearch r = find_peaks(w, y);
  ASSERT_EQ(r.peaks.size(), 2u) << r.no_peak_reason;
  // Precondition, checked on the analytic curve: valley above the small peak's half power.
  double valley = 10.0;
  for (double x = 1.0e5; x < 1.025e5; x += 1.0) valley = std::min(valley, f(x));
  const double small_peak = f(argmax(f, 1.02e5, 1.03e5));
  ASSERT_GT(valley, small_peak / std::sqrt(2.0));
  EXPECT_TRUE(r.peaks[0].half_power_width.has_value());
  EXPECT_FALSE(r.peaks[1].half_power_width.has_value());
  EXPECT_FALSE(r.peaks[1].q_factor.has_value());
}

TEST(Peaks, FlatSpectrumGivesAnExplicitNoPeak) {
  const auto w = paper_grid(1e5);
  const std::vector<double> y(w.size(), 3e-6);
  const PeakSearch r = find_peaks(w, y);
  EXPECT_TRUE(r.peaks.empty());
  EXPECT_NE(r.no_peak_reason.find("flat"), std::string::npos) << r.no_peak_reason;
}

TEST(Peaks, MaximumAtTheWindowEdgeIsNotAPeak) {
  // A resonance at 2.6e5 seen through ω < 2.5e5: the spectrum only rises towards the edge.
  const auto w = paper_grid(6e5);
  const auto y = sample(w, [](double x) { return oscillator(x, 2.6e5, 30); });
  PeakOptions o;
  o.omega_max = 2.5e5;
  const PeakSearch r = find_peaks(w, y, o);
  EXPECT_TRUE(r.peaks.empty());
  EXPECT_NE(r.no_peak_reason.find("edge"), std::string::npos) << r.no_peak_reason;
  // Without the cut-off the same data has its peak.
  EXPECT_EQ(find_peaks(w, y).peaks.size(), 1u);
}

TEST(Peaks, PeakNextToTheEdgeHasLittleProminenceAndAClippedWindow) {
  // Grid maximum at index 1: its left base is the edge sample, so its prominence is tiny and by
  // default it is refused with a reason; with the threshold off it is fitted on a clipped window.
  std::vector<double> w, y;
  for (int i = 0; i < 40; ++i) {
    w.push_back(1e4 + 100.0 * i);
    const double x = (w.back() - 1.012e4) / 800.0;
    y.push_back(1.0 / (1.0 + x * x));
  }
  PeakSearch r = find_peaks(w, y);
  EXPECT_TRUE(r.peaks.empty());
  EXPECT_NE(r.no_peak_reason.find("prominence"), std::string::npos) << r.no_peak_reason;
  PeakOptions o;
  o.min_relative_prominence = 0.0;
  r = find_peaks(w, y, o);
  ASSERT_EQ(r.peaks.size(), 1u) << r.no_peak_reason;
  EXPECT_EQ(r.peaks[0].grid_index, 1u);
  EXPECT_TRUE(r.peaks[0].window_clipped);
  EXPECT_EQ(r.peaks[0].fit_points, 5u);
  EXPECT_TRUE(r.peaks[0].refined);
  EXPECT_LT(std::abs(r.peaks[0].omega - 1.012e4), 10.0);  // a tenth of the grid step
  EXPECT_FALSE(r.peaks[0].half_power_width.has_value());  // the left crossing is off the data
}

TEST(Peaks, RejectsBadInput) {
  std::vector<double> w{1, 2, 3, 4}, y{0, 1, 0, 1};
  EXPECT_THROW(find_peaks(w, y), InputError);  // fewer than 5 points
  w = {1, 2, 3, 4, 5, 6};
  y = {0, 1, 2, 1, 0, 0};
  EXPECT_NO_THROW(find_peaks(w, y));
  y[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(find_peaks(w, y), InputError);
  y[2] = -2;
  EXPECT_THROW(find_peaks(w, y), InputError);  // not an amplitude spectrum
  y[2] = 2;
  std::vector<double> bad_w{1, 2, 2, 4, 5, 6};
  EXPECT_THROW(find_peaks(bad_w, y), InputError);
  std::vector<double> short_y{0, 1, 2};
  EXPECT_THROW(find_peaks(w, short_y), InputError);
  PeakOptions o;
  o.fit_half_window = 1;
  EXPECT_THROW(find_peaks(w, y, o), InputError);
  o = {};
  o.omega_min = 5;
  o.omega_max = 4;
  EXPECT_THROW(find_peaks(w, y, o), InputError);
  o = {};
  o.omega_max = 3.5;  // leaves 3 points
  EXPECT_THROW(find_peaks(w, y, o), InputError);
}

}  // namespace
}  // namespace gs::analysis
