#pragma once
// Constant directional torque rolling resistance (paper Eq. 7 after Goniva et al. 2012;
// LIGGGHTS rolling_friction cdt).
//
//   T_r = mu_r (k_n delta) R_lever w / |w|,  then the twisting part (T_r . n) n is removed
//   torque on i: -T_r, on j: +T_r                                                 [N m]
//
// w = omega_i - omega_j for two beads (omega_i for a bead on a wall). The elastic normal force
// k_n delta excludes damping. R_lever is R* for two beads and R_i for a wall (R* of a wall
// contact), as in the reference (LIGGGHTS 3.8 rolling_model_cdt.h; measured against its binary,
// ARCHITECTURE.md); the paper prints R_i and a radius-weighted mean of the spins, which the
// reference does not use. The torque has no elastic part: at rest it chatters (sign flips every
// step).

#include "dem/contact/lane_vector.hpp"

namespace gs::dem {

/// The torque T_r on L's lanes (on i: -T_r, on j: +T_r); an exact zero where the relative spin is
/// zero.
template <class L>
[[gnu::always_inline]] inline V3<typename L::V> rolling_torque(
    const V3<typename L::V>& relative_spin, const V3<typename L::V>& n,
    typename L::V rolling_friction, typename L::V elastic_normal_force, typename L::V lever) {
  using V = typename L::V;
  const V spin = L::sqrt(dot3(relative_spin, relative_spin));
  const typename L::Mask spinning = L::greater(spin, L::zero());
  const V s = (rolling_friction * elastic_normal_force) * lever / spin;
  V3<V> t = scale3(s, relative_spin);
  t = sub3(t, scale3(dot3(t, n), n));
  return {L::keep(spinning, t.x), L::keep(spinning, t.y), L::keep(spinning, t.z)};
}

}  // namespace gs::dem
