#pragma once
// The least-squares straight line every fit of the analysis layer uses (cycle slopes, log-log
// power laws).

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace gs::analysis {

struct LineFit {
  double slope = 0, intercept = 0;
  double slope_variance = 0;  ///< rss / (n - 2) / sum (x - <x>)^2; 0 for two points
  double r_squared = 0;       ///< 1 - rss / sum (y - <y>)^2 (1 when y has no spread)
};

/// y = intercept + slope x over all points, or over the indices in `subset`, from centred sums;
/// nothing when fewer than two points or x has no spread.
std::optional<LineFit> fit_line(std::span<const double> x, std::span<const double> y,
                                const std::vector<std::size_t>* subset = nullptr);

}  // namespace gs::analysis
