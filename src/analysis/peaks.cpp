#include "analysis/peaks.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

struct Candidate {
  std::size_t index;  // within the search window
  double prominence;
  std::size_t left_base;
  std::size_t right_base;
};

std::vector<std::size_t> local_maxima(std::span<const double> y) {
  std::vector<std::size_t> out;
  const std::size_t n = y.size();
  std::size_t i = 1;
  while (i + 1 < n) {
    if (y[i - 1] < y[i]) {
      std::size_t ahead = i + 1;
      while (ahead + 1 < n && y[ahead] == y[i]) ++ahead;
      if (y[ahead] < y[i]) {
        out.push_back((i + ahead - 1) / 2);
        i = ahead;
        continue;
      }
    }
    ++i;
  }
  return out;
}

Candidate prominence(std::span<const double> y, std::size_t peak) {
  Candidate c{peak, 0.0, peak, peak};
  double left_min = y[peak];
  for (std::size_t j = peak + 1; j-- > 0;) {
    if (y[j] > y[peak]) break;
    if (y[j] < left_min) {
      left_min = y[j];
      c.left_base = j;
    }
  }
  double right_min = y[peak];
  for (std::size_t j = peak; j < y.size(); ++j) {
    if (y[j] > y[peak]) break;
    if (y[j] < right_min) {
      right_min = y[j];
      c.right_base = j;
    }
  }
  c.prominence = y[peak] - std::max(left_min, right_min);
  return c;
}

/// Cubic refinement; leaves `p` as the grid maximum if the cubic is unusable.
void refine(std::span<const double> w, std::span<const double> y, std::size_t i,
            const PeakOptions& o, Peak& p) {
  const std::size_t n = w.size();
  const double fit_floor = o.fit_level * y[i];
  std::size_t lo = i, hi = i;
  while (lo > 0 && i - lo < o.fit_half_window && (i - lo < 2 || y[lo - 1] >= fit_floor)) --lo;
  while (hi + 1 < n && hi - i < o.fit_half_window && (hi - i < 2 || y[hi + 1] >= fit_floor)) ++hi;
  p.window_clipped = i - lo < 2 || hi - i < 2;
  // Next to an edge, borrow points from the open side so the cubic keeps a residual to spare.
  while (hi - lo + 1 < 5 && hi + 1 < n && hi - i < o.fit_half_window) ++hi;
  while (hi - lo + 1 < 5 && lo > 0 && i - lo < o.fit_half_window) --lo;
  if (!p.window_clipped) {
    // Equal point counts on both sides: a lopsided window tilts the cubic and biases the peak.
    const std::size_t k = std::min(i - lo, hi - i);
    lo = i - k;
    hi = i + k;
  }
  p.fit_points = hi - lo + 1;
  const double step = 0.5 * (w[std::min(n - 1, i + 1)] - w[i > 0 ? i - 1 : 0]);
  p.omega_uncertainty = 0.5 * step;
  if (p.fit_points < 5) return;

  const auto m = static_cast<Eigen::Index>(p.fit_points);
  const double s = std::max(w[hi] - w[i], w[i] - w[lo]);
  Eigen::MatrixXd v(m, 4);
  Eigen::VectorXd yy(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double u = (w[lo + static_cast<std::size_t>(k)] - w[i]) / s;
    v(k, 0) = 1.0;
    v(k, 1) = u;
    v(k, 2) = u * u;
    v(k, 3) = u * u * u;
    yy(k) = y[lo + static_cast<std::size_t>(k)];
  }
  const Eigen::Vector4d c = v.colPivHouseholderQr().solve(yy);
  const double rss = (v * c - yy).squaredNorm();
  p.fit_residual_rms = std::sqrt(rss / static_cast<double>(m));

  // Roots of p'(u) = 3c3 u² + 2c2 u + c1, in the cancellation-free form.
  const double qa = 3.0 * c(3), qb = 2.0 * c(2), qc = c(1);
  std::vector<double> roots;
  if (std::abs(qa) <= 1e-12 * (std::abs(qb) + std::abs(qc))) {
    if (qb != 0.0) roots.push_back(-qc / qb);
  } else {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      if (q != 0.0) roots.push_back(qc / q);
      roots.push_back(q / qa);
    }
  }
  // Accept a maximum anywhere inside the fitted window, not only between the grid maximum's
  // neighbours: with noise the grid maximum itself may sit a step or two off the true top.
  const double u_lo = (w[lo] - w[i]) / s;
  const double u_hi = (w[hi] - w[i]) / s;
  for (double u : roots) {
    const double curv = 2.0 * c(2) + 6.0 * c(3) * u;
    if (!(curv < 0.0) || u < u_lo || u > u_hi) continue;
    p.refined = true;
    p.omega = w[i] + s * u;
    p.height = c(0) + u * (c(1) + u * (c(2) + u * c(3)));
    const Eigen::Vector4d g = Eigen::Vector4d(0.0, 1.0, 2.0 * u, 3.0 * u * u) / (-curv);
    if (m > 4) {
      const Eigen::Matrix4d cov =
          (rss / static_cast<double>(m - 4)) * (v.transpose() * v).inverse();
      p.omega_uncertainty = s * std::sqrt(std::max(0.0, g.dot(cov * g)));
      // At the top p' = 0, so the root's own uncertainty moves the value only at second order.
      const Eigen::Vector4d h(1.0, u, u * u, u * u * u);
      p.height_uncertainty = std::sqrt(std::max(0.0, h.dot(cov * h)));
    }
    return;
  }
}

/// Interpolated half-power crossing walking from `from` in direction `dir` (±1), not past
/// `limit`; empty if the curve does not fall to `level` first or rises above `ceiling`.
std::optional<double> crossing(std::span<const double> w, std::span<const double> y,
                               std::size_t from, std::size_t limit, int dir, double level,
                               double ceiling) {
  std::size_t j = from;
  while (j != limit) {
    const std::size_t k = dir > 0 ? j + 1 : j - 1;
    if (y[k] > ceiling) return std::nullopt;
    if (y[k] < level) return w[j] + (level - y[j]) / (y[k] - y[j]) * (w[k] - w[j]);
    j = k;
  }
  return std::nullopt;
}

}  // namespace

PeakSearch find_peaks(std::span<const double> omega, std::span<const double> y,
                      const PeakOptions& options) {
  detail::require_same_size(omega, "The frequency array ω", y, "the spectrum values");
  detail::require_finite(omega, "The frequency array ω");
  detail::require_finite(y, "The spectrum value");
  detail::require_strictly_increasing(omega, "The frequency array ω");
  // Fit window and half-power levels are fractions of the peak height, which only mean
  // something for an amplitude or power spectrum.
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] < 0.0) {
      throw InputError(msg("The spectrum value at ω = ", omega[i], " rad/s is ", y[i],
                           "; peaks are sought in non-negative amplitude or power spectra."));
    }
  }
  if (!(options.fit_level >= 0.0 && options.fit_level < 1.0)) {
    throw InputError(msg("fit_level is ", options.fit_level,
                         "; a fraction in [0, 1) of the peak height was expected."));
  }
  if (options.fit_half_window < 2) {
    throw InputError(msg("fit_half_window is ", options.fit_half_window,
                         "; a third-order fit needs at least 2 grid points on each side."));
  }
  if (!(options.omega_max > options.omega_min)) {
    throw InputError(msg("The peak search window [", options.omega_min, ", ", options.omega_max,
                         ") rad/s is empty; omega_max must exceed omega_min."));
  }
  const auto lo_it = std::lower_bound(omega.begin(), omega.end(), options.omega_min);
  const auto hi_it = std::lower_bound(omega.begin(), omega.end(), options.omega_max);
  const auto lo = static_cast<std::size_t>(lo_it - omega.begin());
  const auto hi = static_cast<std::size_t>(hi_it - omega.begin());
  PeakSearch out;
  out.points_searched = hi - lo;
  if (out.points_searched < 5) {
    throw InputError(msg("The peak search window [", options.omega_min, ", ", options.omega_max,
                         ") rad/s holds ", out.points_searched,
                         " spectrum points; at least 5 are needed to detect and fit a peak."));
  }
  const std::span<const double> w = omega.subspan(lo, hi - lo);
  const std::span<const double> yw = y.subspan(lo, hi - lo);
  const auto [min_it, max_it] = std::minmax_element(yw.begin(), yw.end());
  const double range = *max_it - *min_it;
  out.prominence_threshold =
      std::max(options.min_prominence, options.min_relative_prominence * range);
  if (!(range > 1e-12 * std::max(std::abs(*max_it), std::abs(*min_it))) || range == 0.0) {
    out.no_peak_reason = msg("No peak: the spectrum is flat (all ", out.points_searched,
                             " values within rounding of ", *max_it, ") over the search window.");
    return out;
  }

  std::vector<Candidate> kept;
  double best_prominence = 0.0;
  for (std::size_t i : local_maxima(yw)) {
    const Candidate c = prominence(yw, i);
    best_prominence = std::max(best_prominence, c.prominence);
    if (c.prominence >= out.prominence_threshold && c.prominence > 0.0) kept.push_back(c);
  }
  if (kept.empty()) {
    const auto imax = static_cast<std::size_t>(max_it - yw.begin());
    if (imax == 0 || imax + 1 == yw.size()) {
      out.no_peak_reason = msg(
          "No peak: the largest value lies at the edge of the search window (ω = ", w[imax],
          " rad/s), so it cannot be confirmed as a resonance, and no interior local maximum has "
          "prominence ≥ ",
          out.prominence_threshold, " (largest found: ", best_prominence, ").");
    } else {
      out.no_peak_reason =
          msg("No peak: no local maximum has prominence ≥ ", out.prominence_threshold,
              " (largest found: ", best_prominence, ").");
    }
    return out;
  }

  const double level_factor = options.power_spectrum ? 0.5 : 1.0 / std::sqrt(2.0);
  for (const Candidate& c : kept) {
    Peak p;
    p.grid_index = lo + c.index;
    p.grid_omega = w[c.index];
    p.grid_height = yw[c.index];
    p.omega = p.grid_omega;
    p.height = p.grid_height;
    p.prominence = c.prominence;
    refine(w, yw, c.index, options, p);
    const double level = level_factor * p.height;
    const double ceiling = std::max(p.height, p.grid_height);
    // Bases are window indices; a base on the window edge means "no higher point on that side",
    // and then the crossing may be sought in the data beyond the window.
    const std::size_t left_limit = c.left_base == 0 ? 0 : lo + c.left_base;
    const std::size_t right_limit =
        c.right_base + 1 == yw.size() ? y.size() - 1 : lo + c.right_base;
    const auto left = crossing(omega, y, p.grid_index, left_limit, -1, level, ceiling);
    const auto right = crossing(omega, y, p.grid_index, right_limit, +1, level, ceiling);
    if (left && right) {
      p.half_power_width = *right - *left;
      p.q_factor = p.omega / *p.half_power_width;
    }
    out.peaks.push_back(p);
  }
  return out;
}

PeakSearch find_peaks(const Spectrum& spectrum, const PeakOptions& options) {
  return find_peaks(spectrum.omega, spectrum.local_strain, options);
}

}  // namespace gs::analysis
