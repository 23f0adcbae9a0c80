#include "analysis/hertz_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

/// A curve in (ln ε, ln ω), sorted by ln ε.
struct LogCurve {
  std::vector<double> lx, ly;
  bool covers(double x) const { return x >= lx.front() && x <= lx.back(); }
  double at(double x) const {
    const auto it = std::upper_bound(lx.begin(), lx.end(), x);
    std::size_t j = static_cast<std::size_t>(it - lx.begin());
    j = std::clamp<std::size_t>(j, 1, lx.size() - 1);
    const double f = (x - lx[j - 1]) / (lx[j] - lx[j - 1]);
    return ly[j - 1] + f * (ly[j] - ly[j - 1]);
  }
};

std::vector<LogCurve> to_log(std::span<const ResonanceCurve> curves, double alpha, double beta,
                             double sref) {
  std::vector<LogCurve> out;
  for (const ResonanceCurve& c : curves) {
    const double ls = std::log(sref / c.stress);
    std::vector<std::size_t> order(c.strain.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return c.strain[a] < c.strain[b]; });
    LogCurve lc;
    for (std::size_t i : order) {
      lc.lx.push_back(std::log(c.strain[i]) + beta * ls);
      lc.ly.push_back(std::log(c.omega[i]) + alpha * ls);
    }
    out.push_back(std::move(lc));
  }
  return out;
}

struct Spread {
  double rms = 0.0;
  std::size_t points = 0;
};

Spread leave_one_out_spread(const std::vector<LogCurve>& cs) {
  double sum = 0.0;
  Spread s;
  for (std::size_t c = 0; c < cs.size(); ++c) {
    for (std::size_t p = 0; p < cs[c].lx.size(); ++p) {
      const double x = cs[c].lx[p];
      double m = 0.0;
      int k = 0;
      for (std::size_t d = 0; d < cs.size(); ++d) {
        if (d == c || !cs[d].covers(x)) continue;
        m += cs[d].at(x);
        ++k;
      }
      if (k == 0) continue;
      const double r = cs[c].ly[p] - m / k;
      sum += r * r;
      ++s.points;
    }
  }
  s.rms = s.points > 0 ? std::sqrt(sum / static_cast<double>(s.points)) : 0.0;
  return s;
}

}  // namespace

HertzCollapse collapse_hertz(std::span<const ResonanceCurve> curves,
                             const HertzScalingOptions& options) {
  if (curves.size() < 2) {
    throw InputError(msg("The Hertz collapse was given ", curves.size(),
                         " curves; at least 2 stresses are needed to compare."));
  }
  detail::require_finite(options.omega_exponent, "The frequency scaling exponent");
  detail::require_finite(options.strain_exponent, "The strain scaling exponent");
  detail::require_positive(options.reference_stress, "The reference stress σ_ref (Pa)");
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const ResonanceCurve& rc = curves[c];
    const std::string name = msg("Curve ", c, " (σ = ", rc.stress, " Pa)");
    detail::require_positive(rc.stress, msg(name, ": the stress σ (Pa)"));
    detail::require_same_size(rc.strain, name + " strain", rc.omega, "its ω");
    detail::require_min_size(rc.strain, 2, name, "to interpolate along the curve");
    detail::require_finite(rc.strain, name + " strain");
    detail::require_finite(rc.omega, name + " ω");
    detail::require_positive(rc.strain, name + " strain");
    detail::require_positive(rc.omega, name + " ω");
    std::vector<double> sorted = rc.strain;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      throw InputError(msg(name,
                           " repeats a strain value; each strain may appear once per "
                           "curve (average repeated measurements first)."));
    }
  }

  const double sref = options.reference_stress;
  const auto scaled = to_log(curves, options.omega_exponent, options.strain_exponent, sref);
  const Spread s = leave_one_out_spread(scaled);
  if (s.points < options.min_overlap_points) {
    throw InputError(msg("After scaling with exponents ω ∝ σ^", options.omega_exponent,
                         " and ε ∝ σ^", options.strain_exponent, " the curves share only ",
                         s.points, " overlapping strain points; at least ",
                         options.min_overlap_points, " are needed to measure a collapse."));
  }
  HertzCollapse out;
  out.spread_scaled = s.rms;
  out.overlap_points_scaled = s.points;
  const Spread u = leave_one_out_spread(to_log(curves, 0.0, 0.0, sref));
  out.overlap_points_unscaled = u.points;
  if (u.points < options.min_overlap_points) {
    out.note = msg("The unscaled curves share only ", u.points,
                   " overlapping strain points, so there is no unscaled spread to compare with.");
  } else if (u.rms == 0.0) {
    out.spread_unscaled = 0.0;
    out.note = "The unscaled curves already coincide, so the ratio is undefined.";
  } else {
    out.spread_unscaled = u.rms;
    out.quality = s.rms / u.rms;
  }

  double xmin = scaled[0].lx.front(), xmax = scaled[0].lx.back();
  for (std::size_t c = 0; c < scaled.size(); ++c) {
    ResonanceCurve rc;
    rc.stress = curves[c].stress;
    for (std::size_t p = 0; p < scaled[c].lx.size(); ++p) {
      rc.strain.push_back(std::exp(scaled[c].lx[p]));
      rc.omega.push_back(std::exp(scaled[c].ly[p]));
    }
    out.scaled.push_back(std::move(rc));
    xmin = std::min(xmin, scaled[c].lx.front());
    xmax = std::max(xmax, scaled[c].lx.back());
  }
  const std::size_t mp = std::max<std::size_t>(options.master_points, 2);
  for (std::size_t g = 0; g < mp; ++g) {
    const double x =
        g + 1 == mp ? xmax
                    : xmin + (xmax - xmin) * static_cast<double>(g) / static_cast<double>(mp - 1);
    double m = 0.0;
    int k = 0;
    for (const LogCurve& lc : scaled) {
      if (!lc.covers(x)) continue;
      m += lc.at(x);
      ++k;
    }
    out.master_strain.push_back(std::exp(x));
    out.master_omega.push_back(k > 0 ? std::exp(m / k) : std::nan(""));
    out.master_count.push_back(k);
  }
  return out;
}

}  // namespace gs::analysis
