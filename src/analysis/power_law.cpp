#include "analysis/power_law.hpp"

#include <cmath>
#include <vector>

#include "analysis/checks.hpp"
#include "analysis/line_fit.hpp"
#include "analysis/student_t.hpp"
#include "core/error.hpp"

namespace gs::analysis {

PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y, double confidence) {
  detail::require_same_size(x, "The power-law abscissa x", y, "the ordinate y");
  detail::require_min_size(x, 3, "The power-law data",
                           "for an exponent with a confidence interval");
  detail::require_finite(x, "The power-law abscissa x");
  detail::require_finite(y, "The power-law ordinate y");
  detail::require_positive(x, "The power-law abscissa x");
  detail::require_positive(y, "The power-law ordinate y");
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError(msg("The confidence level is ", confidence,
                         "; a value strictly between 0 and 1 was expected (e.g. 0.95)."));
  }
  const std::size_t n = x.size();
  std::vector<double> lx(n), ly(n);
  for (std::size_t i = 0; i < n; ++i) {
    lx[i] = std::log(x[i]);
    ly[i] = std::log(y[i]);
  }
  const std::optional<LineFit> line = fit_line(lx, ly);
  if (!line) {
    throw InputError(msg("All ", n, " abscissae equal ", x[0],
                         "; a power law needs at least two distinct x values."));
  }
  PowerLawFit out;
  out.samples = n;
  out.confidence = confidence;
  out.exponent = line->slope;
  out.prefactor = std::exp(line->intercept);
  out.r_squared = line->r_squared;
  out.exponent_stderr = std::sqrt(line->slope_variance);
  const double t = student_t_quantile(0.5 * (1.0 + confidence), static_cast<double>(n - 2));
  out.exponent_low = out.exponent - t * out.exponent_stderr;
  out.exponent_high = out.exponent + t * out.exponent_stderr;
  return out;
}

}  // namespace gs::analysis
