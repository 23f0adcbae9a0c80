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

/// The term as the contact law evaluates it (contact_law.hpp), on the lanes of a lane set L,
/// from the contact's precomputed coefficient c = 4/3 Y* sqrt(R*) (mixing.hpp): k_n = c
/// sqrt(delta). `sqrt_delta` is kept for the damping, which reuses it.
template <class L>
struct HertzTerm {
  typename L::V sqrt_delta;  ///< sqrt(delta) [m^(1/2)]
  typename L::V stiffness;   ///< k_n [N/m]
  typename L::V force;       ///< k_n delta [N]
};

template <class L>
[[gnu::always_inline]] inline HertzTerm<L> hertz_term(typename L::V coefficient,
                                                      typename L::V overlap) {
  const typename L::V sqrt_delta = L::sqrt(overlap);
  const typename L::V stiffness = coefficient * sqrt_delta;
  return {sqrt_delta, stiffness, stiffness * overlap};
}

/// Elastic energy stored in a Hertz contact: U = 8/15 Y* sqrt(R*) delta^(5/2) = 2/5 k_n delta^2.
inline Real hertz_energy(Real effective_youngs, Real effective_radius, Real overlap) {
  return (8.0 / 15.0) * effective_youngs * std::sqrt(effective_radius) * std::pow(overlap, 2.5);
}

}  // namespace gs::dem
