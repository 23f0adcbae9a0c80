#pragma once
// Air damping (paper Eq. 1, last term): F = -gamma_a v on every bead [N], gamma_a [kg/s].
// Applied to translation only, as LIGGGHTS' fix viscous does.

#include "core/types.hpp"
#include "dem/integrate/row.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // see integrate/row.hpp

namespace gs::dem {

/// velocity: a bead record's velocity row (its fourth entry, 1/m, is not a velocity).
[[gnu::always_inline]] inline Row air_damping_force(Real gamma_air, Row velocity) {
  return -gamma_air * xyz(velocity);
}

}  // namespace gs::dem

#pragma GCC diagnostic pop
