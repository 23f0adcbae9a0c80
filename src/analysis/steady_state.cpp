#include "analysis/steady_state.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

namespace {

std::complex<double> fundamental(std::span<const double> t, std::span<const double> x,
                                 double omega) {
  const std::size_t n = t.size();
  // Times centred on the window, so that the trend and offset columns are well conditioned.
  const double mid = 0.5 * (t.front() + t.back()), span = t.back() - t.front();
  const auto rows = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd a(rows, 4);
  Eigen::VectorXd b(rows);
  const double x0 = x[n / 2];  // removes a large offset (a layer height) before the solve
  for (std::size_t k = 0; k < n; ++k) {
    const auto r = Eigen::Index(k);
    a(r, 0) = std::sin(omega * t[k]);
    a(r, 1) = std::cos(omega * t[k]);
    a(r, 2) = 1;
    a(r, 3) = span > 0 ? (t[k] - mid) / span : 0;
    b(r) = x[k] - x0;
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  // a sin + b cos = Im((a + i b) e^{i omega t}).
  return {c(0), c(1)};
}

}  // namespace

Settling settling(std::span<const double> t, std::span<const double> x, double omega,
                  std::size_t window, double tolerance) {
  if (t.size() != x.size())
    throw InputError(msg("settling: ", t.size(), " times for ", x.size(), " samples"));
  if (window < 4 || x.size() < 2 * window)
    throw InputError(msg("settling: windows of ", window, " samples need at least 4 each and ",
                         2 * window, " samples in all; there are ", x.size()));
  if (!(omega > 0) || !(tolerance > 0))
    throw InputError(msg("settling: omega = ", omega, " rad/s and tolerance = ", tolerance,
                         ": both must be positive"));
  const std::size_t n = x.size();
  detail::require_finite(x.subspan(n - 2 * window), "The settling series");
  detail::require_finite(t.subspan(n - 2 * window), "The settling times");
  Settling s;
  s.last = fundamental(t.subspan(n - window), x.subspan(n - window), omega);
  s.previous =
      fundamental(t.subspan(n - 2 * window, window), x.subspan(n - 2 * window, window), omega);
  const double size = std::abs(s.last);
  s.change = size > 0 ? std::abs(s.last - s.previous) / size
                      : (std::abs(s.previous) > 0 ? std::numeric_limits<double>::infinity() : 0.0);
  s.settled = s.change <= tolerance;
  return s;
}

}  // namespace gs::analysis
