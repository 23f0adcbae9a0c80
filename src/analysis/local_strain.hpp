#pragma once
// Dynamic local strain (and wall stress, and slab-by-slab mode shapes) from sampled time series
// recorded while the sample is driven at one frequency.
//
// Paper, "Tests under compressional vibration": "the instantaneous strain is determined as the
// relative difference between the local layer height l(t) and its average l_ωi over the last
// N' = 60 periods of the system driven at ω_i: ε_ωi(t) = (l(t) − l_ωi)/l_ωi", then detrended by
// a one-period moving average and fitted with ε_local sin(ωt + φ). "The system is driven for
// N (= 100) periods ... data are averaged over the last N' = 60 periods ... Measurements are made
// 50 times per period."

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "analysis/detrend.hpp"
#include "analysis/sine_fit.hpp"

namespace gs::analysis {

struct OscillationOptions {
  std::size_t samples_per_period = 50;  ///< paper: 50 measurements per period
  std::size_t periods_averaged = 60;    ///< N': the window is the last N' periods of the series
  int harmonics = 1;                    ///< fit kω for k = 1..harmonics
  EdgeMode edge = EdgeMode::Trim;       ///< see detrend_moving_average
  double t0 = 0.0;  ///< time (s) of the first sample, measured from the drive's zero phase
};

/// How the series is turned into the oscillating quantity before detrending.
enum class Normalisation {
  RelativeToMean,  ///< q(t) = (v(t) − ⟨v⟩)/⟨v⟩: strain from a height; needs ⟨v⟩ > 0
  DeviationFromMean,  ///< q(t) = v(t) − ⟨v⟩: e.g. wall stress oscillation in Pa
};

struct OscillationFit {
  double omega = 0.0;      ///< rad/s
  double mean = 0.0;       ///< ⟨v⟩ over the last N' periods (the paper's l_ωi), units of v
  double amplitude = 0.0;  ///< ε_local (dimensionless) or stress amplitude (units of v)
  double phase = 0.0;      ///< φ of amplitude·sin(ωt + φ), rad
  SineFit fit;             ///< the full fit of the detrended q(t), harmonics included
  std::size_t first_sample = 0;  ///< index in the input of the first sample fitted
  std::size_t samples_used = 0;  ///< samples fitted (N'·samples_per_period less trimmed edges)
};

/// The general recipe: window = last N'·samples_per_period samples; ⟨v⟩ over it; q(t) as
/// `norm` says; q detrended over the whole series given (so earlier samples, if any, support the
/// left edge of the window; with exactly N' periods the Trim edge drops half a period at each
/// end); then fit_sine_uniform at ω with dt = 2π/(ω·samples_per_period). Throws gs::InputError
/// for a series shorter than the window, non-finite samples, ω ≤ 0, fewer than 2 samples per
/// period, or ⟨v⟩ ≤ 0 with RelativeToMean.
OscillationFit fit_oscillation(std::span<const double> values, double omega,
                               const OscillationOptions& options, Normalisation norm);

/// ε_local and its phase from a probing-layer height series l(t) (m); the paper's method.
OscillationFit local_strain(std::span<const double> layer_height, double omega,
                            const OscillationOptions& options = {});

/// Wall-stress oscillation amplitude (Pa) and phase from a wall stress series σ(t) (Pa).
OscillationFit wall_stress_oscillation(std::span<const double> wall_stress, double omega,
                                       const OscillationOptions& options = {});

/// Vertical profile of the local strain (the paper's Fig. 5 mode shapes).
struct ModeShape {
  double omega = 0.0;
  std::vector<double> y;            ///< slab centre heights, m
  std::vector<double> mean_height;  ///< ⟨l⟩ of each slab, m
  std::vector<double> amplitude;    ///< ε_local of each slab
  std::vector<double> phase;        ///< φ of each slab, rad
  /// amplitude × sign(cos(φ − φ_ref)), φ_ref the phase of the slab with the largest amplitude:
  /// slabs moving in antiphase get a negative sign, so a node of the standing wave shows as a
  /// sign change.
  std::vector<double> signed_amplitude;
};

/// Applies local_strain to every slab. `slab_heights` holds one column per slab (rows are
/// samples, so each slab is contiguous in Eigen's column-major storage); `slab_y` gives the slab
/// centres. Throws gs::InputError if the column count and slab_y differ, plus local_strain's
/// errors (the message names the slab).
ModeShape mode_shape(const Eigen::Ref<const Eigen::MatrixXd>& slab_heights,
                     std::span<const double> slab_y, double omega,
                     const OscillationOptions& options = {});

}  // namespace gs::analysis
