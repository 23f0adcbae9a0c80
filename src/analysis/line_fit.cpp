#include "analysis/line_fit.hpp"

namespace gs::analysis {

std::optional<LineFit> fit_line(std::span<const double> x, std::span<const double> y,
                                const std::vector<std::size_t>* subset) {
  const std::size_t n = subset ? subset->size() : x.size();
  if (n < 2) return std::nullopt;
  auto at = [&](std::size_t k) { return subset ? (*subset)[k] : k; };
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[at(k)];
    my += y[at(k)];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = x[at(k)] - mx, dy = y[at(k)] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > 0.0)) return std::nullopt;
  LineFit l;
  l.slope = sxy / sxx;
  l.intercept = my - l.slope * mx;
  // From the residuals themselves: syy - slope sxy cancels catastrophically for a near-exact line.
  double rss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = (y[at(k)] - my) - l.slope * (x[at(k)] - mx);
    rss += r * r;
  }
  l.slope_variance = n > 2 ? rss / static_cast<double>(n - 2) / sxx : 0.0;
  l.r_squared = syy > 0.0 ? 1.0 - rss / syy : 1.0;
  return l;
}

}  // namespace gs::analysis
