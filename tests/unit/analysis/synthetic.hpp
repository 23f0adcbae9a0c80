#pragma once
// Synthetic inputs with closed-form answers, shared by the analysis tests.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/rng.hpp"

namespace gs::analysis::testing {

constexpr double kPi = std::numbers::pi;

/// Reproducible standard normal draws (Box–Muller on the counter RNG).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed, std::uint64_t stream = 0) : rng_(seed, stream) {}
  double operator()() {
    const double u1 = 1.0 - rng_.next();  // (0, 1], keeps the log finite
    const double u2 = rng_.next();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  CounterRng rng_;
};

/// |H(ω)| of a driven damped oscillator, normalised to 1 at ω → 0:
/// ω0² / sqrt((ω0² − ω²)² + (ω ω0/Q)²).
inline double oscillator(double w, double w0, double q) {
  const double a = w0 * w0 - w * w;
  const double b = w * w0 / q;
  return w0 * w0 / std::sqrt(a * a + b * b);
}

/// Closed-form resonance of |H|: the maximum sits at ω_r = ω0 sqrt(1 − 1/(2Q²)).
inline double oscillator_peak(double w0, double q) {
  return w0 * std::sqrt(1.0 - 0.5 / (q * q));
}

/// Closed-form full width at half power of |H|: with s = ω², |H|⁻² ∝ s² − b s + ω0⁴,
/// b = ω0²(2 − 1/Q²), whose minimum D_min = ω0⁴ − b²/4; half power where it is 2·D_min.
inline double oscillator_half_power_width(double w0, double q) {
  const double b = w0 * w0 * (2.0 - 1.0 / (q * q));
  const double w04 = w0 * w0 * w0 * w0;
  const double dmin = w04 - 0.25 * b * b;
  const double c = w04 - 2.0 * dmin;
  const double root = std::sqrt(b * b - 4.0 * c);
  return std::sqrt(0.5 * (b + root)) - std::sqrt(0.5 * (b - root));
}

/// The paper's frequency grid (from 6.2e3 rad/s in steps of 1.9e2 rad/s) up to `w_end`.
inline std::vector<double> paper_grid(double w_end) {
  std::vector<double> w;
  for (int i = 0;; ++i) {
    const double x = 6.2e3 + 1.9e2 * i;
    if (x > w_end) break;
    w.push_back(x);
  }
  return w;
}

}  // namespace gs::analysis::testing
