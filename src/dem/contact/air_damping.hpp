#pragma once
// Air damping (paper Eq. 1, last term): F = -gamma_a v on every bead [N], gamma_a [kg/s].
// Applied to translation only, as LIGGGHTS' fix viscous does.

#include "core/types.hpp"

namespace gs::dem {

inline Vec3 air_damping_force(Real gamma_air, const Vec3& velocity) {
  return -gamma_air * velocity;
}

}  // namespace gs::dem
