#pragma once
// Independent reference for a head-on Hertz impact with the viscoelastic damping of
// src/dem/contact/viscoelastic_damping.hpp, obtained by integrating the contact ODE with a
// fine classical Runge-Kutta step (no code of the stepper is used).
//
// In the units L = (m* v0^2 / K)^(2/5), T = L / v0 with K = 4/3 Y* sqrt(R*), the normal motion
//     m* d'' = -(K d^(3/2) + gamma0 d^(1/4) d'),   gamma0 = 2 sqrt(5/6) |beta| sqrt(2 Y* sqrt(R*)
//     m*)
// becomes x'' = -(x^(3/2) + c x^(1/4) x') with c = 2 sqrt(5/4) |beta| (beta from e), x(0) = 0,
// x'(0) = 1: every dimensionless result depends on e only.

namespace gs::validation {

struct DampedHertzReference {
  double restitution = 0;   ///< rebound over impact normal speed [-]
  double duration = 0;      ///< contact duration [T]
  double max_overlap = 0;   ///< [L]
  double max_force = 0;     ///< max of the total normal force [m* v0 / T]
  double abs_impulse = 0;   ///< integral of |F_n| dt over the contact [m* v0]
  double net_impulse = 0;   ///< integral of F_n dt over the contact [m* v0], = 1 + e
  double mean_overlap = 0;  ///< |F_n|-weighted mean overlap [L] (for the lever R - delta/2)
};

/// Integrates the dimensionless impact with step h [T].
DampedHertzReference damped_hertz_reference(double restitution, double h = 2e-5);

/// Physical scales of an impact with normal speed v0 [m/s].
struct HertzScales {
  double length;  ///< L [m]
  double time;    ///< T [s]
  double force;   ///< m* v0 / T [N]
};
HertzScales hertz_scales(double effective_youngs, double effective_radius, double effective_mass,
                         double v0);

/// Elastic closed forms (Johnson 1985, Chung & Ooi 2011 Eq. 7-9).
double hertz_max_overlap(double effective_youngs, double effective_radius, double effective_mass,
                         double v0);
double hertz_max_force(double effective_youngs, double effective_radius, double max_overlap);
double hertz_contact_duration(double effective_youngs, double effective_radius,
                              double effective_mass, double v0);

}  // namespace gs::validation
