#include "analysis/detrend.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

DetrendResult detrend_moving_average(std::span<const double> x, std::size_t window, EdgeMode edge) {
  if (window < 2) {
    throw InputError(msg("The moving-average window is ", window,
                         " samples; at least 2 samples per drive period are needed."));
  }
  detail::require_min_size(x, window + 1, "The signal to detrend",
                           "so that at least one centred one-period window fits");
  detail::require_finite(x, "The signal to detrend");

  const std::size_t n = x.size();
  const std::size_t h = window / 2;
  const bool even = window % 2 == 0;
  const double inv = 1.0 / static_cast<double>(window);

  // Valid centres i ∈ [h, n − h) for odd windows; for even windows the 2×m average needs x[i±h],
  // which is the same range. Running sum over the m (odd) or m − 1 (even) inner samples.
  const std::size_t first = h;
  const std::size_t last = n - h;  // exclusive
  std::vector<double> trend_valid(last - first);
  // The sum runs over x − x[0]: a layer height of millimetres oscillating by nanometres would
  // otherwise lose the oscillation's digits in the running sum's rounding.
  const double ref = x[0];
  const std::size_t inner = even ? h - 1 : h;  // inner half-width
  double sum = 0.0;
  for (std::size_t k = first - inner; k <= first + inner; ++k) sum += x[k] - ref;
  for (std::size_t i = first; i < last; ++i) {
    if (i > first) sum += (x[i + inner] - ref) - (x[i - inner - 1] - ref);
    double t = sum;
    if (even) t += 0.5 * ((x[i - h] - ref) + (x[i + h] - ref));
    trend_valid[i - first] = ref + t * inv;
  }

  DetrendResult out;
  if (edge == EdgeMode::Trim) {
    out.first_index = first;
    out.trend = std::move(trend_valid);
  } else {
    out.first_index = 0;
    out.trend.resize(n);
    const std::size_t nv = trend_valid.size();
    for (std::size_t i = 0; i < nv; ++i) out.trend[first + i] = trend_valid[i];
    // Slope from the edge trend value and the one a period inside; with a single valid centre
    // the trend is held constant.
    const std::size_t span = std::min(window, nv - 1);
    const double left_slope =
        span > 0 ? (trend_valid[span] - trend_valid[0]) / static_cast<double>(span) : 0.0;
    const double right_slope =
        span > 0 ? (trend_valid[nv - 1] - trend_valid[nv - 1 - span]) / static_cast<double>(span)
                 : 0.0;
    for (std::size_t i = 0; i < first; ++i) {
      out.trend[i] = trend_valid[0] - left_slope * static_cast<double>(first - i);
    }
    for (std::size_t i = last; i < n; ++i) {
      out.trend[i] = trend_valid[nv - 1] + right_slope * static_cast<double>(i - (last - 1));
    }
  }
  out.residual.resize(out.trend.size());
  for (std::size_t i = 0; i < out.trend.size(); ++i) {
    out.residual[i] = x[out.first_index + i] - out.trend[i];
  }
  return out;
}

PolynomialDetrendResult detrend_polynomial(std::span<const double> t, std::span<const double> x,
                                           int degree) {
  if (degree < 0 || degree > 10) {
    throw InputError(msg("The polynomial detrend degree is ", degree,
                         "; a degree between 0 and 10 was expected."));
  }
  detail::require_same_size(t, "The time array", x, "the signal");
  detail::require_min_size(x, static_cast<std::size_t>(degree) + 2, "The signal to detrend",
                           "to fit the polynomial with at least one residual degree of freedom");
  detail::require_finite(t, "The time array");
  detail::require_finite(x, "The signal to detrend");
  detail::require_strictly_increasing(t, "The time array");

  const auto n = static_cast<Eigen::Index>(x.size());
  const int p = degree + 1;
  PolynomialDetrendResult out;
  out.t_mid = 0.5 * (t.front() + t.back());
  out.t_half = 0.5 * (t.back() - t.front());
  Eigen::MatrixXd v(n, p);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = (t[static_cast<std::size_t>(i)] - out.t_mid) / out.t_half;
    double pw = 1.0;
    for (int k = 0; k < p; ++k, pw *= u) v(i, k) = pw;
  }
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
  const Eigen::VectorXd c = v.colPivHouseholderQr().solve(xv);
  const Eigen::VectorXd trend = v * c;
  out.coefficients.assign(c.data(), c.data() + p);
  out.trend.assign(trend.data(), trend.data() + n);
  out.residual.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out.residual[i] = x[i] - out.trend[i];
  return out;
}

}  // namespace gs::analysis
