#pragma once
// Hertz normal contact (paper Eq. 1-2, with Y* where the paper prints Y_g).
//
//   F_n = k_n delta,  k_n = 4/3 Y* sqrt(R* delta)      [N], secant stiffness [N/m]
//
// i.e. F_n = 4/3 Y* sqrt(R*) delta^(3/2). The paper writes k_n = 4/3 Y_g sqrt(R*) and
// F = k_n delta^(3/2); LIGGGHTS (normal_model hertz) folds the sqrt(delta) into k_n, which is
// the form used here because the damping and tangential terms need sqrt(R* delta) too.

#include <cmath>

#include "core/types.hpp"

namespace gs::dem {

struct HertzNormal {
  Real sqrt_r_delta;  ///< sqrt(R* delta) [m]
  Real stiffness;     ///< k_n [N/m]
  Real force;         ///< elastic normal force k_n delta, repulsive positive [N]
};

inline HertzNormal hertz_normal(Real effective_youngs, Real effective_radius, Real overlap) {
  HertzNormal h;
  h.sqrt_r_delta = std::sqrt(effective_radius * overlap);
  h.stiffness = (4.0 / 3.0) * effective_youngs * h.sqrt_r_delta;
  h.force = h.stiffness * overlap;
  return h;
}

/// The same from the contact's precomputed coefficient c = 4/3 Y* sqrt(R*) (mixing.hpp):
/// k_n = c sqrt(delta). `sqrt_r_delta` then holds sqrt(delta), which the damping reuses.
inline HertzNormal hertz_normal_from_coefficient(Real coefficient, Real overlap) {
  HertzNormal h;
  h.sqrt_r_delta = std::sqrt(overlap);
  h.stiffness = coefficient * h.sqrt_r_delta;
  h.force = h.stiffness * overlap;
  return h;
}

/// Elastic energy stored in a Hertz contact: U = 8/15 Y* sqrt(R*) delta^(5/2) = 2/5 k_n delta^2.
inline Real hertz_energy(Real effective_youngs, Real effective_radius, Real overlap) {
  return (8.0 / 15.0) * effective_youngs * std::sqrt(effective_radius) * std::pow(overlap, 2.5);
}

}  // namespace gs::dem
