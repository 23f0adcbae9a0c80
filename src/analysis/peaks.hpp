#pragma once
// Resonance peaks of a spectrum: detection by prominence, sub-grid refinement by a cubic fit.
//
// Paper, "Resonance, Hertzian scaling and softening": "The resonances ω satisfying
// ω < 2.5·10^5 rad/s are extracted detecting and fitting each peak with a third-order
// polynomial".

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"

namespace gs::analysis {

struct PeakOptions {
  /// A local maximum is a peak if its prominence is at least
  /// max(min_prominence, min_relative_prominence · (max y − min y)) over the search window.
  double min_prominence = 0.0;
  double min_relative_prominence = 0.05;
  /// The cubic is fitted over the contiguous points around the grid maximum y_i with
  /// y ≥ fit_level·y_i, but at least 2 and at most fit_half_window points on each side: a cubic
  /// describes only the top of a resonance, so a fixed window would bias broad and narrow peaks
  /// alike.
  double fit_level = 0.9;
  std::size_t fit_half_window = 8;
  /// Only points with omega_min ≤ ω < omega_max are searched (paper: omega_max = 2.5e5 rad/s).
  double omega_min = 0.0;
  double omega_max = std::numeric_limits<double>::infinity();
  /// false: y is an amplitude (ε_local), half power at y = H/√2; true: y is a power, at H/2.
  bool power_spectrum = false;
};

struct Peak {
  double omega = 0.0;              ///< refined peak frequency, rad/s
  double height = 0.0;             ///< refined peak value, units of y
  double omega_uncertainty = 0.0;  ///< 1σ of omega from the cubic fit's residual scatter, rad/s
  /// 1σ of height from the same fit (the cubic's value at its top, first order); 0 when the
  /// cubic was not used. A noisy softened plateau makes it large: it bounds how well any plan
  /// can reproduce the peak's value.
  double height_uncertainty = 0.0;
  double prominence = 0.0;     ///< topographic prominence of the grid maximum, units of y
  std::size_t grid_index = 0;  ///< index of the grid maximum in the input arrays
  double grid_omega = 0.0;     ///< ω at the grid maximum
  double grid_height = 0.0;    ///< y at the grid maximum
  /// Full width at half power, from linear interpolation of the two crossings; empty when the
  /// curve does not fall to half power before its prominence base or the data edge.
  std::optional<double> half_power_width;
  std::optional<double> q_factor;  ///< omega / half_power_width
  /// false when the cubic could not be used (fewer than 5 points, or no maximum of the cubic
  /// inside the fitted window); omega is then the grid maximum and omega_uncertainty half the
  /// local grid step.
  bool refined = false;
  bool window_clipped = false;  ///< the fit window was cut by the edge of the search window
  std::size_t fit_points = 0;
  double fit_residual_rms = 0.0;
};

struct PeakSearch {
  std::vector<Peak> peaks;     ///< sorted by increasing ω
  std::string no_peak_reason;  ///< empty when peaks were found; a sentence otherwise
  std::size_t points_searched = 0;
  double prominence_threshold = 0.0;
};

/// Finds and refines peaks of y(ω).
///
/// Local maxima: y_i > y_{i−1} and y_i > y_{i+1} (a flat top counts once, at its middle);
/// a maximum at the first or last searched point is not a peak, since it cannot be told from a
/// peak outside the window. Prominence (as in topography): y_i − max(min y over [L, i],
/// min y over [i, R]) where L, R are the nearest points higher than y_i, or the window edges.
/// Refinement: least-squares cubic p(u) = Σ c_k u^k, u = (ω − ω_i)/s, over the 2·h + 1 grid
/// points around i; the peak is the root of p'(u) with p''(u) < 0. Its 1σ uncertainty is
/// s·sqrt(gᵀ C g), with C = RSS/(m − 4)·(VᵀV)⁻¹ the coefficient covariance and
/// g = −(0, 1, 2u, 3u²)/p''(u) the sensitivity of the root (implicit differentiation of p' = 0).
/// Half-power crossings are searched on the full input, not only the search window.
/// Throws gs::InputError for mismatched or non-finite arrays, a negative y (y must be an
/// amplitude or a power), ω not strictly increasing,
/// fit_half_window < 2, omega_max ≤ omega_min, or fewer than 5 points in the search window.
/// A flat spectrum or one without a sufficiently prominent interior maximum returns no peaks
/// and says why in no_peak_reason.
PeakSearch find_peaks(std::span<const double> omega, std::span<const double> y,
                      const PeakOptions& options = {});

/// find_peaks on the ε_local column of a spectrum.
PeakSearch find_peaks(const Spectrum& spectrum, const PeakOptions& options = {});

}  // namespace gs::analysis
