#pragma once
// Removal of the slowly evolving part of a sampled signal before the sine fit.
//
// Paper, "Tests under compressional vibration": "The strain is composed of a slowly-evolving
// component due to the relaxation of the specimen and a component oscillating at drive frequency.
// We remove the slowly-evolving component by subtracting a moving-average window with a length
// equivalent to one period of the system."

#include <cstddef>
#include <span>
#include <vector>

namespace gs::analysis {

/// What to do where the centred one-period window does not fit inside the series.
enum class EdgeMode {
  /// Drop the first and last h samples (h = window/2): only samples whose trend is a true
  /// one-period average are kept. Default, because a shortened window no longer cancels the
  /// drive oscillation and would leak it into the trend.
  Trim,
  /// Keep every sample: the trend is extended past the last full window with the straight line
  /// through the trend at the edge and one period inside it.
  LinearExtrapolate,
};

struct DetrendResult {
  std::vector<double> residual;  ///< x − trend, for samples first_index, first_index+1, ...
  std::vector<double> trend;     ///< the subtracted slow component, same indexing
  std::size_t first_index = 0;   ///< index in the input of residual[0]
};

/// Centred moving-average detrend with a window of `window` samples (one drive period).
///
/// trend_i = Σ_k w_k x_{i+k}. For odd m = window: w_k = 1/m for |k| ≤ (m−1)/2. For even m: the
/// centred "2×m" average, w_k = 1/m for |k| < m/2 and 1/(2m) for |k| = m/2 (the mean of the two
/// m-sample averages straddling i). Both sum a whole period, so a sinusoid whose period is m
/// samples, and its harmonics, cancel exactly, while a linear drift passes unchanged.
/// Cost O(n) through a running sum. Throws gs::InputError for window < 2, fewer than window + 1
/// samples, or a non-finite sample.
DetrendResult detrend_moving_average(std::span<const double> x, std::size_t window,
                                     EdgeMode edge = EdgeMode::Trim);

struct PolynomialDetrendResult {
  std::vector<double> residual;      ///< x − p(t), every sample
  std::vector<double> trend;         ///< p(t_i)
  std::vector<double> coefficients;  ///< p(t) = Σ_k c_k u^k with u = (t − t_mid)/t_half
  double t_mid = 0.0;                ///< centre of the time span
  double t_half = 1.0;               ///< half the time span
};

/// Least-squares polynomial detrend of the given degree: an alternative when the drift is smooth
/// over the whole record. Time is mapped to u ∈ [−1, 1] before the fit (QR on the Vandermonde
/// matrix) to keep it well conditioned. Throws gs::InputError for degree < 0 or > 10, fewer than
/// degree + 2 samples, mismatched or non-finite inputs, or non-increasing t.
PolynomialDetrendResult detrend_polynomial(std::span<const double> t, std::span<const double> x,
                                           int degree);

namespace detail {

/// The kernel of detrend_moving_average without input checks, for callers that validated x
/// (window ≥ 2, x.size() > window, all finite): writes the trend at the valid centres
/// i ∈ [window/2, n − window/2) to trend[0 .. n − 2·(window/2)).
void moving_average_valid(std::span<const double> x, std::size_t window, double* trend);

}  // namespace detail

}  // namespace gs::analysis
