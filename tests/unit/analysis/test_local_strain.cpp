#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/local_strain.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::Gaussian;
using testing::kPi;

double wrap(double a) {
  return std::remainder(a, 2.0 * kPi);
}

struct Layer {
  double w = 1.2e5;      // rad/s
  double l0 = 2.4e-3;    // m, 0.2 l_y of a 1.2 cm sample
  double eps = 3e-6;     // strain amplitude relative to l0
  double phase = 0.9;    // rad
  double relax = -2e-4;  // relaxation strain reached after many periods
  double tau_periods = 30;
  double noise = 0.0;  // relative white noise
  int periods = 100;
  int spp = 50;

  std::vector<double> heights(std::uint64_t seed = 1) const {
    Gaussian g(seed);
    std::vector<double> l;
    const double dt = 2 * kPi / (w * spp);
    const double tau = tau_periods * 2 * kPi / w;
    for (int i = 0; i < periods * spp; ++i) {
      const double t = i * dt;
      const double drift = relax * (1.0 - std::exp(-t / tau));
      l.push_back(l0 * (1.0 + drift + eps * std::sin(w * t + phase) + noise * g()));
    }
    return l;
  }
};

// The strain is formed with the window mean ⟨l⟩, so the expected amplitude is ε·l0/⟨l⟩.
double window_mean(const std::vector<double>& l, std::size_t window) {
  double s = 0.0;
  for (std::size_t i = l.size() - window; i < l.size(); ++i) s += l[i];
  return s / static_cast<double>(window);
}

TEST(LocalStrain, PaperRecipeRecoversAmplitudeAndPhaseUnderDriftAndNoise) {
  Layer layer;
  layer.noise = 1e-6;
  const auto l = layer.heights();
  const OscillationFit f = local_strain(l, layer.w);
  const double mean = window_mean(l, 3000);
  const double expected = layer.eps * layer.l0 / mean;
  // 2975 samples used (half a period trimmed at the end); noise on ε is noise·l0/⟨l⟩.
  ASSERT_EQ(f.samples_used, 2975u);
  ASSERT_EQ(f.first_sample, 2000u);
  const double stderr_a = layer.noise * std::sqrt(2.0 / 2975.0);
  EXPECT_NEAR(f.mean, mean, 1e-15);
  EXPECT_NEAR(f.amplitude, expected, 5 * stderr_a);
  EXPECT_NEAR(wrap(f.phase - layer.phase), 0.0, 5 * stderr_a / expected);
  EXPECT_GT(f.fit.variance_explained, 0.8);
}

TEST(LocalStrain, WithoutNoiseTheDriftLeavesOnlyATinyBias) {
  Layer layer;
  const auto l = layer.heights();
  const OscillationFit f = local_strain(l, layer.w);
  const double expected = layer.eps * layer.l0 / window_mean(l, 3000);
  EXPECT_NEAR(f.amplitude, expected, 1e-4 * expected);
  EXPECT_NEAR(wrap(f.phase - layer.phase), 0.0, 1e-4);
}

TEST(LocalStrain, SeriesOfExactlyTheAveragingWindowLosesHalfAPeriodAtEachEnd) {
  Layer layer;
  layer.periods = 60;
  const auto l = layer.heights();
  const OscillationFit f = local_strain(l, layer.w);
  EXPECT_EQ(f.first_sample, 25u);
  EXPECT_EQ(f.samples_used, 2950u);
  const double expected = layer.eps * layer.l0 / window_mean(l, 3000);
  EXPECT_NEAR(f.amplitude, expected, 1e-4 * expected);
  EXPECT_NEAR(wrap(f.phase - layer.phase), 0.0, 1e-4);
}

TEST(LocalStrain, StartTimeSetsThePhaseOrigin) {
  // Samples starting a quarter period after the drive's zero: the phase is still the drive's.
  Layer layer;
  layer.relax = 0.0;
  layer.periods = 60;
  std::vector<double> l;
  const double dt = 2 * kPi / (layer.w * 50), t0 = 0.25 * 2 * kPi / layer.w;
  for (int i = 0; i < 3000; ++i) {
    l.push_back(layer.l0 * (1 + layer.eps * std::sin(layer.w * (t0 + i * dt) + layer.phase)));
  }
  OscillationOptions o;
  o.t0 = t0;
  EXPECT_NEAR(wrap(local_strain(l, layer.w, o).phase - layer.phase), 0.0, 1e-6);
  o.t0 = 0.0;  // wrong origin: off by exactly ωt0 = π/2
  EXPECT_NEAR(wrap(local_strain(l, layer.w, o).phase - layer.phase - kPi / 2), 0.0, 1e-6);
}

TEST(LocalStrain, HarmonicsAreReported) {
  Layer layer;
  layer.relax = 0.0;
  std::vector<double> l;
  const double dt = 2 * kPi / (layer.w * 50);
  for (int i = 0; i < 5000; ++i) {
    const double t = i * dt;
    l.push_back(layer.l0 * (1 + 1e-5 * std::sin(layer.w * t) + 2e-6 * std::sin(2 * layer.w * t)));
  }
  OscillationOptions o;
  o.harmonics = 3;
  const OscillationFit f = local_strain(l, layer.w, o);
  const double m = window_mean(l, 3000);
  ASSERT_EQ(f.fit.harmonic_amplitudes.size(), 3u);
  EXPECT_NEAR(f.fit.harmonic_amplitudes[0], 1e-5 * layer.l0 / m, 1e-12);
  EXPECT_NEAR(f.fit.harmonic_amplitudes[1], 2e-6 * layer.l0 / m, 1e-12);
  EXPECT_NEAR(f.fit.harmonic_amplitudes[2], 0.0, 1e-12);
}

TEST(WallStress, AmplitudeInPascalAboutTheMean) {
  const double w = 8e4, dt = 2 * kPi / (w * 50);
  std::vector<double> s;
  for (int i = 0; i < 5000; ++i) {
    const double t = i * dt;
    s.push_back(6.95e5 + 50.0 * t * w / (2 * kPi) + 300.0 * std::sin(w * t + 1.0));
  }
  const OscillationFit f = wall_stress_oscillation(s, w);
  EXPECT_NEAR(f.amplitude, 300.0, 1e-7);
  EXPECT_NEAR(f.phase, 1.0, 1e-9);
  EXPECT_NEAR(f.mean, 6.95e5 + 50.0 * (2000 + 4999) / 2.0 / 50.0, 1e-6);
}

TEST(ModeShape, HalfWavelengthProfileChangesSignAtTheNode) {
  // λ/2 standing wave over the sample height L: the strain amplitude varies as cos(πy/L).
  const double w = 1.5e5, dt = 2 * kPi / (w * 50), L = 1.2e-2, eps0 = 1e-5;
  const int slabs = 10, n = 3000;
  Eigen::MatrixXd h(n, slabs);
  std::vector<double> y;
  for (int s = 0; s < slabs; ++s) {
    y.push_back((s + 0.3) * L / slabs);  // off-centre: slab 0 is the unique maximum
    const double shape = std::cos(kPi * y.back() / L);
    for (int i = 0; i < n; ++i) h(i, s) = 1.2e-3 * (1 + eps0 * shape * std::sin(w * i * dt + 0.2));
  }
  const ModeShape m = mode_shape(h, y, w);
  ASSERT_EQ(m.amplitude.size(), 10u);
  for (int s = 0; s < slabs; ++s) {
    const double shape = std::cos(kPi * y[s] / L);
    const double mean = h.col(s).mean();
    EXPECT_NEAR(m.signed_amplitude[s], eps0 * shape * 1.2e-3 / mean, 1e-12) << "slab " << s;
    EXPECT_NEAR(m.amplitude[s], std::abs(eps0 * shape) * 1.2e-3 / mean, 1e-12) << "slab " << s;
  }
}

TEST(LocalStrain, RejectsBadInput) {
  Layer layer;
  layer.periods = 59;  // shorter than N' = 60
  EXPECT_THROW(local_strain(layer.heights(), layer.w), InputError);
  layer.periods = 100;
  auto l = layer.heights();
  EXPECT_THROW(local_strain(l, 0.0), InputError);
  OscillationOptions o;
  o.samples_per_period = 1;
  EXPECT_THROW(local_strain(l, layer.w, o), InputError);
  o = {};
  o.periods_averaged = 0;
  EXPECT_THROW(local_strain(l, layer.w, o), InputError);
  std::vector<double> negative(l.size(), -1.0);
  EXPECT_THROW(local_strain(negative, layer.w), InputError);
  EXPECT_NO_THROW(wall_stress_oscillation(negative, layer.w));  // a stress may be negative
  l[4321] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(local_strain(l, layer.w), InputError);
}

TEST(ModeShape, ErrorsNameTheSlab) {
  Eigen::MatrixXd h = Eigen::MatrixXd::Constant(3000, 3, 1e-3);
  std::vector<double> y{1e-3, 2e-3};
  EXPECT_THROW(mode_shape(h, y, 1e5), InputError);
  y.push_back(3e-3);
  h(10, 2) = std::numeric_limits<double>::quiet_NaN();
  try {
    mode_shape(h, y, 1e5);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Slab 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::analysis
