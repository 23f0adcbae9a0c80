#pragma once
// Student's t distribution, for confidence intervals of fitted exponents.

namespace gs::analysis {

/// The t with P(T <= t) = p for Student's t with `dof` degrees of freedom (Boost.Math's
/// students_t_distribution, to about 1e-15 relative). Throws gs::InputError for p outside (0, 1)
/// or dof not positive and finite.
double student_t_quantile(double p, double dof);

}  // namespace gs::analysis
