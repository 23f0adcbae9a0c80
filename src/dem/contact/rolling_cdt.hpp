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

#include <cmath>

#include "core/types.hpp"

namespace gs::dem {

inline Vec3 rolling_torque(const Vec3& relative_spin, const Vec3& n, Real rolling_friction,
                           Real elastic_normal_force, Real lever) {
  const Real spin = relative_spin.norm();
  if (!(spin > 0)) return Vec3::Zero();
  Vec3 t = (rolling_friction * elastic_normal_force * lever / spin) * relative_spin;
  t -= t.dot(n) * n;
  return t;
}

}  // namespace gs::dem
