#pragma once
// Least-squares fit of a sinusoid of known frequency (and optionally its harmonics) to a signal.
//
// Paper, "Tests under compressional vibration": "Finally we fit the amplitude and phase of the
// sinus ε_local sin(ωt + φ) on the remaining strain oscillation." The paper's sweeps also show
// harmonics ("Harmonics are visible", Fig. 3), hence the optional 2ω, 3ω, ... terms.

#include <cstddef>
#include <span>
#include <vector>

namespace gs::analysis {

/// x(t) ≈ offset + Σ_{k=1..H} A_k sin(kωt + φ_k). Fields without index refer to k = 1.
struct SineFit {
  double omega = 0.0;               ///< drive angular frequency ω, rad/s
  double amplitude = 0.0;           ///< A_1 ≥ 0, units of x
  double phase = 0.0;               ///< φ_1 ∈ (−π, π], rad
  double offset = 0.0;              ///< constant term, units of x
  double amplitude_stderr = 0.0;    ///< 1σ of A_1 from the residual scatter (white-noise model)
  double phase_stderr = 0.0;        ///< 1σ of φ_1, rad
  double residual_rms = 0.0;        ///< sqrt(Σ r_i² / n), units of x
  double variance_explained = 0.0;  ///< 1 − Σ r_i² / Σ (x_i − x̄)²; 0 for a constant signal
  std::vector<double> harmonic_amplitudes;  ///< A_1..A_H (index 0 is the fundamental)
  std::vector<double> harmonic_phases;      ///< φ_1..φ_H, rad
  std::size_t samples = 0;                  ///< n
};

/// Fit at known ω with harmonics 1..H on arbitrary sample times t (s).
///
/// Linear least squares on the basis {1, sin kωt, cos kωt}: a_k sin kωt + b_k cos kωt =
/// A_k sin(kωt + φ_k) with A_k = hypot(a_k, b_k), φ_k = atan2(b_k, a_k). The (2H+1)² normal
/// equations are accumulated in one O(n·H²) pass over mean-centred x (centring avoids the
/// cancellation a large offset, such as a layer height, would cause) and solved by LDLT; a second
/// pass computes the residuals exactly. Throws gs::InputError for ω ≤ 0, H outside 1..20, fewer
/// than 2H + 2 samples, mismatched or non-finite inputs, or sample times that cannot separate the
/// basis functions (e.g. a record much shorter than one period).
SineFit fit_sine(std::span<const double> t, std::span<const double> x, double omega,
                 int harmonics = 1);

/// The same fit for uniform sampling t_i = t0 + i·dt. sin/cos are advanced by complex rotation
/// (re-seeded exactly every 1024 samples) instead of being evaluated per sample, which makes
/// this the fast path for sweeps. Also throws if a harmonic reaches the Nyquist frequency (kω·dt ≥
/// π).
SineFit fit_sine_uniform(std::span<const double> x, double t0, double dt, double omega,
                         int harmonics = 1);

namespace detail {

/// fit_sine_uniform for a caller that has already checked every sample of x is finite; all
/// other checks still apply.
SineFit fit_sine_uniform_finite(std::span<const double> x, double t0, double dt, double omega,
                                int harmonics);

}  // namespace detail

}  // namespace gs::analysis
