#pragma once
// Student's t distribution, for confidence intervals of fitted exponents.

namespace gs::analysis {

/// Regularised incomplete beta function I_x(a, b), by the continued fraction of Numerical
/// Recipes §6.4 (modified Lentz), for a, b > 0 and 0 ≤ x ≤ 1.
double incomplete_beta(double a, double b, double x);

/// P(T ≤ t) for Student's t with `dof` degrees of freedom: 1 − ½ I_{ν/(ν+t²)}(ν/2, ½) for t ≥ 0.
double student_t_cdf(double t, double dof);

/// The t with P(T ≤ t) = p, by bisection on student_t_cdf (to ~1e-12 relative). Throws
/// gs::InputError for p outside (0, 1) or dof ≤ 0.
double student_t_quantile(double p, double dof);

}  // namespace gs::analysis
