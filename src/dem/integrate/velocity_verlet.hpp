#pragma once
// Velocity Verlet for translation and rotation, split as LIGGGHTS' fix nve/sphere:
//   first half:  v += dt/2 F/m,  x += dt v,  w += dt/2 T/I     (before the force evaluation)
//   second half: v += dt/2 F/m,  w += dt/2 T/I                  (after it)
// The contact kernels see the half-step velocities, which is also what moved the positions.
// Spheres need no orientation for these contact laws, so none is integrated.
//
// Written on the rows of a bead record (dem/simd/pair_kernel_args.hpp: x, r | v, 1/m | w, 1/I),
// one vector operation for three components, with force and torque rows whose fourth entry is
// zero, so that the fourth entries (r, 1/m, 1/I) come out unchanged.

#include "dem/integrate/row.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // see integrate/row.hpp

namespace gs::dem {

[[gnu::always_inline]] inline void half_kick(Row& v, Row& w, Row f, Row t, Real dt) {
  const Real kick_v = 0.5 * dt * v[3], kick_w = 0.5 * dt * w[3];
  v = fma_row(broadcast(kick_v), f, v);
  w = fma_row(broadcast(kick_w), t, w);
}

[[gnu::always_inline]] inline void half_kick_and_drift(Row& x, Row& v, Row& w, Row f, Row t,
                                                       Real dt) {
  half_kick(v, w, f, t, dt);
  x = fma_row(broadcast(dt), xyz(v), x);
}

}  // namespace gs::dem

#pragma GCC diagnostic pop
