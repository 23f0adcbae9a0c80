#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/sine_fit.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::Gaussian;
using testing::kPi;

double wrap(double a) {
  return std::remainder(a, 2.0 * kPi);
}

TEST(SineFit, ExactSineAtIrregularTimes) {
  const double w = 1.3e5, amp = 1.7, ph = 0.4, off = 0.3;
  CounterRng rng(7, 0);
  std::vector<double> t, x;
  for (int i = 0; i < 400; ++i) {
    t.push_back((i + 0.8 * rng.next()) * 1.1e-6);
    x.push_back(off + amp * std::sin(w * t.back() + ph));
  }
  const SineFit f = fit_sine(t, x, w);
  EXPECT_NEAR(f.amplitude, amp, 1e-12);
  EXPECT_NEAR(wrap(f.phase - ph), 0.0, 1e-12);
  EXPECT_NEAR(f.offset, off, 1e-12);
  EXPECT_LT(f.residual_rms, 1e-13);
  EXPECT_NEAR(f.variance_explained, 1.0, 1e-14);
  EXPECT_EQ(f.samples, 400u);
}

TEST(SineFit, UniformPathMatchesGeneralPathWithHarmonics) {
  const double w = 2.0 * kPi * 1000.0, dt = 1.0 / (1000.0 * 50), t0 = 0.0123;
  std::vector<double> t, x;
  for (int i = 0; i < 3000; ++i) {
    t.push_back(t0 + i * dt);
    x.push_back(2.0 + std::sin(w * t.back() + 0.1) + 0.2 * std::sin(2 * w * t.back() - 0.5) +
                0.05 * std::sin(3 * w * t.back() + 2.0));
  }
  const SineFit a = fit_sine(t, x, w, 3);
  const SineFit b = fit_sine_uniform(x, t0, dt, w, 3);
  const double amps[] = {1.0, 0.2, 0.05};
  const double phases[] = {0.1, -0.5, 2.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.harmonic_amplitudes[k], amps[k], 1e-11) << "harmonic " << k + 1;
    EXPECT_NEAR(b.harmonic_amplitudes[k], amps[k], 1e-11) << "harmonic " << k + 1;
    EXPECT_NEAR(wrap(a.harmonic_phases[k] - phases[k]), 0.0, 1e-10) << "harmonic " << k + 1;
    EXPECT_NEAR(wrap(b.harmonic_phases[k] - phases[k]), 0.0, 1e-10) << "harmonic " << k + 1;
  }
  EXPECT_NEAR(b.offset, 2.0, 1e-12);
  EXPECT_NEAR(b.amplitude, b.harmonic_amplitudes[0], 0.0);
}

TEST(SineFit, ManyHarmonicsAndARaggedSampleCount) {
  // Six harmonics (the run-time-sized path) on 403 samples (not a multiple of the SIMD width).
  const double w = 7.0, dt = 2.0 * kPi / (7.0 * 32);
  std::vector<double> x;
  for (int i = 0; i < 403; ++i) {
    double v = -0.5;
    for (int k = 1; k <= 6; ++k) v += (0.1 * k) * std::sin(k * w * i * dt + 0.2 * k);
    x.push_back(v);
  }
  const SineFit f = fit_sine_uniform(x, 0.0, dt, w, 6);
  ASSERT_EQ(f.harmonic_amplitudes.size(), 6u);
  for (int k = 1; k <= 6; ++k) {
    EXPECT_NEAR(f.harmonic_amplitudes[k - 1], 0.1 * k, 1e-12) << "harmonic " << k;
    EXPECT_NEAR(wrap(f.harmonic_phases[k - 1] - 0.2 * k), 0.0, 1e-11) << "harmonic " << k;
  }
  EXPECT_NEAR(f.offset, -0.5, 1e-12);
  const SineFit three = fit_sine_uniform(std::span(x).first(403), 0.0, dt, w, 3);
  EXPECT_NEAR(three.residual_rms, std::sqrt((0.16 + 0.25 + 0.36) / 2.0), 0.01);
}

TEST(SineFit, FundamentalOnlyFitReportsTheHarmonicAsResidual) {
  const double w = 1.0, dt = 2.0 * kPi / 50;
  std::vector<double> x;
  for (int i = 0; i < 5000; ++i) x.push_back(std::sin(w * i * dt) + 0.3 * std::sin(2 * w * i * dt));
  const SineFit f = fit_sine_uniform(x, 0.0, dt, w, 1);
  EXPECT_NEAR(f.amplitude, 1.0, 1e-12);
  // Residual is the untouched 2ω term: rms 0.3/√2; explained = 1/(1 + 0.09).
  EXPECT_NEAR(f.residual_rms, 0.3 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.variance_explained, 1.0 / 1.09, 1e-12);
}

TEST(SineFit, PhaseConvention) {
  const double w = 3.0, dt = 2.0 * kPi / (3.0 * 40);
  std::vector<double> c, s;
  for (int i = 0; i < 400; ++i) {
    c.push_back(std::cos(w * i * dt));   // sin(ωt + π/2)
    s.push_back(-std::sin(w * i * dt));  // sin(ωt + π)
  }
  EXPECT_NEAR(fit_sine_uniform(c, 0.0, dt, w).phase, kPi / 2, 1e-12);
  EXPECT_NEAR(std::cos(fit_sine_uniform(s, 0.0, dt, w).phase), -1.0, 1e-12);
}

TEST(SineFit, NoisyFitWithinTheNoiseLimitAndHonestErrorBars) {
  // White noise σ on n samples over whole periods: var(a) = var(b) = 2σ²/n, so
  // stderr(A) = σ√(2/n) and stderr(φ) = σ√(2/n)/A.
  const double w = 1e5, amp = 3e-6, ph = -1.1, sigma = 1e-6;
  const int n = 3000;
  const double dt = 2 * kPi / (w * 50);
  const double expected_stderr = sigma * std::sqrt(2.0 / n);
  double sq_err_a = 0.0, sq_err_p = 0.0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    Gaussian g(42, static_cast<std::uint64_t>(trial));
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = amp * std::sin(w * i * dt + ph) + sigma * g();
    const SineFit f = fit_sine_uniform(x, 0.0, dt, w);
    EXPECT_NEAR(f.amplitude, amp, 5 * expected_stderr);
    EXPECT_NEAR(wrap(f.phase - ph), 0.0, 5 * expected_stderr / amp);
    EXPECT_NEAR(f.amplitude_stderr, expected_stderr, 0.1 * expected_stderr);
    EXPECT_NEAR(f.phase_stderr, expected_stderr / amp, 0.1 * expected_stderr / amp);
    EXPECT_NEAR(f.residual_rms, sigma, 0.1 * sigma);
    sq_err_a += (f.amplitude - amp) * (f.amplitude - amp);
    sq_err_p += wrap(f.phase - ph) * wrap(f.phase - ph);
  }
  // The scatter over trials matches the reported error bar (±20 % for 200 trials).
  EXPECT_NEAR(std::sqrt(sq_err_a / trials), expected_stderr, 0.2 * expected_stderr);
  EXPECT_NEAR(std::sqrt(sq_err_p / trials), expected_stderr / amp, 0.2 * expected_stderr / amp);
}

TEST(SineFit, SmallOscillationOnALargeOffset) {
  // A 1.2 cm layer oscillating by 12 pm: centring keeps ~1e-13 relative accuracy of the offset.
  const double w = 1e5, dt = 2 * kPi / (w * 50), l0 = 1.2e-2, amp = 1.2e-11;
  std::vector<double> x;
  for (int i = 0; i < 3000; ++i) x.push_back(l0 + amp * std::sin(w * i * dt + 0.7));
  const SineFit f = fit_sine_uniform(x, 0.0, dt, w);
  EXPECT_NEAR(f.amplitude, amp, 1e-6 * amp);
  EXPECT_NEAR(f.phase, 0.7, 1e-5);
  EXPECT_NEAR(f.offset, l0, 1e-17);
}

TEST(SineFit, ConstantSignalHasZeroAmplitudeAndNothingExplained) {
  std::vector<double> x(200, 4.0);
  const SineFit f = fit_sine_uniform(x, 0.0, 0.01, 10.0);
  EXPECT_NEAR(f.amplitude, 0.0, 1e-14);
  EXPECT_EQ(f.variance_explained, 0.0);
  EXPECT_NEAR(f.offset, 4.0, 1e-14);
}

TEST(SineFit, RejectsBadInput) {
  std::vector<double> x(3, 1.0);
  EXPECT_THROW(fit_sine_uniform(x, 0.0, 0.1, 1.0), InputError);  // 3 < 2H + 2
  std::vector<double> y(100, 1.0);
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.1, 0.0), InputError);
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.1, -1.0), InputError);
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.0, 1.0), InputError);
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.1, 1.0, 0), InputError);
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.1, 1.0, 21), InputError);
  // 4 samples per period: the 2nd harmonic sits exactly at Nyquist.
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 2 * kPi / 4, 1.0, 2), InputError);
  // A record spanning a millionth of a period cannot separate sin from the offset.
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 1e-8, 1.0), InputError);
  y[50] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(fit_sine_uniform(y, 0.0, 0.1, 1.0), InputError);
  std::vector<double> t(99, 0.0);
  std::vector<double> z(100, 0.0);
  EXPECT_THROW(fit_sine(t, z, 1.0), InputError);
}

}  // namespace
}  // namespace gs::analysis
