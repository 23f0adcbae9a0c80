#pragma once
// When a driven oscillation has settled: the test that ends a frequency step once the probe
// layer's response no longer changes, instead of always driving the paper's N = 100 periods.

#include <complex>
#include <cstddef>
#include <span>

namespace gs::analysis {

struct Settling {
  bool settled = false;
  /// |c_last - c_previous| / |c_last|: the relative change of the fundamental's complex
  /// amplitude between the two windows (amplitude and phase together).
  double change = 0.0;
  std::complex<double> last, previous;  ///< c of x ~ Im(c e^{i omega t}) + a + b t, units of x
};

/// Compares the last `window` samples of x(t) with the `window` before them. Each window is fitted
/// by least squares with {sin omega t, cos omega t, 1, t}: the linear term absorbs the slow drift
/// of a relaxing sample, which would otherwise leak into the fundamental. Settled when the change
/// is at most `tolerance`. Throws gs::InputError for mismatched or non-finite input, fewer than
/// 2 window samples, window < 4, omega <= 0 or tolerance <= 0.
Settling settling(std::span<const double> t, std::span<const double> x, double omega,
                  std::size_t window, double tolerance);

}  // namespace gs::analysis
