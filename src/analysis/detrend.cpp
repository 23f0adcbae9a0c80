#include "analysis/detrend.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

namespace detail {

void moving_average_valid(std::span<const double> x, std::size_t window, double* trend) {
  const std::size_t n = x.size();
  const std::size_t h = window / 2;
  const bool even = window % 2 == 0;
  const double inv = 1.0 / static_cast<double>(window);
  // Valid centres i ∈ [h, n − h); the running sum covers the m (odd) or m − 1 (even) inner
  // samples, the even window's half-weight ends are added afterwards.
  const std::size_t first = h;
  const std::size_t count = n - 2 * h;
  const std::size_t inner = even ? h - 1 : h;
  // Sums run over x − x[0]: a layer height of millimetres oscillating by nanometres would
  // otherwise lose the oscillation's digits in the sums' rounding. The centres are cut into
  // kChains equal stretches, each with its own running sum started exactly: that bounds the
  // drift of each sum and lets the independent additions overlap in the pipeline.
  constexpr std::size_t kChains = 4;
  const double ref = x[0];
  const double* xs = x.data();
  const std::size_t len = count / kChains;
  std::array<double, kChains> sum{};
  std::array<std::size_t, kChains> at{};
  for (std::size_t c = 0; c < kChains; ++c) {
    at[c] = first + c * len;
    if (len == 0) continue;
    for (std::size_t k = at[c] - inner; k <= at[c] + inner; ++k) sum[c] += xs[k] - ref;
    trend[at[c] - first] = sum[c];
  }
  for (std::size_t step = 1; step < len; ++step) {
    for (std::size_t c = 0; c < kChains; ++c) {
      const std::size_t i = at[c] + step;
      sum[c] += (xs[i + inner] - ref) - (xs[i - inner - 1] - ref);
      trend[i - first] = sum[c];
    }
  }
  // The count % kChains centres left over continue the last stretch.
  std::size_t i = first + kChains * len;
  double tail = 0.0;
  if (len == 0) {
    for (std::size_t k = i - inner; k <= i + inner; ++k) tail += xs[k] - ref;
  } else {
    tail = sum[kChains - 1];
    tail += (xs[i + inner] - ref) - (xs[i - inner - 1] - ref);
  }
  for (; i < first + count; ++i) {
    if (i > first + kChains * len) tail += (xs[i + inner] - ref) - (xs[i - inner - 1] - ref);
    trend[i - first] = tail;
  }
  for (std::size_t k = 0; k < count; ++k) {
    double t = trend[k];
    if (even) t += 0.5 * ((xs[k] - ref) + (xs[k + 2 * h] - ref));
    trend[k] = ref + t * inv;
  }
}

}  // namespace detail

DetrendResult detrend_moving_average(std::span<const double> x, std::size_t window, EdgeMode edge) {
  if (window < 2) {
    throw InputError(msg("The moving-average window is ", window,
                         " samples; at least 2 samples per drive period are needed."));
  }
  detail::require_min_size(x, window + 1, "The signal to detrend",
                           "so that at least one centred one-period window fits");
  detail::require_finite(x, "The signal to detrend");

  const std::size_t n = x.size();
  const std::size_t first = window / 2;
  const std::size_t last = n - first;  // exclusive
  std::vector<double> trend_valid(last - first);
  detail::moving_average_valid(x, window, trend_valid.data());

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
