#pragma once
// Power-law fits y = c·x^a by least squares in log–log, with a confidence interval on a.
//
// Paper, "Bulk moduli": "K scales as σ^0.379 being close to the Hertz theory prediction with a
// dependency of σ^(1/3) whereas G scales as σ^0.233".

#include <cstddef>
#include <span>

namespace gs::analysis {

struct PowerLawFit {
  double exponent = 0.0;         ///< a
  double prefactor = 0.0;        ///< c, units of y / units of x^a
  double exponent_stderr = 0.0;  ///< 1σ of a
  double confidence = 0.95;      ///< two-sided level of the interval
  double exponent_low = 0.0;     ///< a − t·stderr
  double exponent_high = 0.0;    ///< a + t·stderr
  double r_squared = 0.0;        ///< in log–log
  std::size_t samples = 0;
};

/// ln y = ln c + a ln x by ordinary least squares; stderr(a) = sqrt(RSS/(n−2)/Σ(ln x − mean)²);
/// the interval is a ± t_{(1+confidence)/2, n−2}·stderr(a) (Student t, residuals assumed
/// independent and normal in ln y). Throws gs::InputError for fewer than 3 points, mismatched,
/// non-finite or non-positive values, a single distinct x, or confidence outside (0, 1).
PowerLawFit fit_power_law(std::span<const double> x, std::span<const double> y,
                          double confidence = 0.95);

}  // namespace gs::analysis
