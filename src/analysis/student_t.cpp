#include "analysis/student_t.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "core/error.hpp"

namespace gs::analysis {

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0)) {
    throw InputError(msg("The probability for a t quantile is ", p,
                         "; a value strictly between 0 and 1 was expected."));
  }
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    throw InputError(msg("The t distribution has ", dof,
                         " degrees of freedom; a positive finite number was expected."));
  }
  if (p == 0.5) return 0.0;
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

}  // namespace gs::analysis
