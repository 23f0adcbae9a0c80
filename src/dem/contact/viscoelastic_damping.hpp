#pragma once
// Collision damping (paper Eq. 3-4 as LIGGGHTS implements them):
//
//   gamma = -2 sqrt(5/6) beta sqrt(S m*),   S_n = 2 Y* sqrt(R* delta),  S_t = 8 G* sqrt(R* delta)
//
// with beta = ln e / sqrt(ln^2 e + pi^2) < 0, so gamma > 0 [kg/s]. The paper prints
// gamma_n = 2 beta (R* delta)^(1/4) sqrt(5/3 m* Y_g), which is the same expression up to the
// factor conventions of its Y_g; we follow the reference. With the small attraction at the end of a
// contact allowed (no clamping of F_n at zero), this reproduces the requested e for Hertz contacts.

#include <cmath>

#include "core/types.hpp"

namespace gs::dem {

/// damping_factor = -2 sqrt(5/6) beta; stiffness_s is S_n or S_t [N/m]; returns gamma [kg/s].
inline Real damping_coefficient(Real damping_factor, Real stiffness_s, Real effective_mass) {
  return damping_factor * std::sqrt(stiffness_s * effective_mass);
}

/// gamma_n on the lanes of L from the contact's coefficient c_d = -2 sqrt(5/6) beta sqrt(2 Y*
/// sqrt(R*) m*) (mixing.hpp) and sqrt(delta): gamma_n = c_d delta^(1/4). gamma_t is
/// sqrt(4 G*/Y*) gamma_n (S_t / S_n = 4 G*/Y*).
template <class L>
[[gnu::always_inline]] inline typename L::V normal_damping(typename L::V coefficient,
                                                           typename L::V sqrt_delta) {
  return coefficient * L::sqrt(sqrt_delta);
}

}  // namespace gs::dem
