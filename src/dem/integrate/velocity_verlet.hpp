#pragma once
// Velocity Verlet for translation and rotation, split as LIGGGHTS' fix nve/sphere:
//   first half:  v += dt/2 F/m,  x += dt v,  w += dt/2 T/I     (before the force evaluation)
//   second half: v += dt/2 F/m,  w += dt/2 T/I                  (after it)
// The contact kernels see the half-step velocities, which is also what moved the positions.
// Spheres need no orientation for these contact laws, so none is integrated.

#include "core/types.hpp"

namespace gs::dem {

// Written per component: these run inside the bead pass, where GCC's inliner budget is spent
// and would otherwise leave Eigen's tiny assignment loops as calls.
[[gnu::always_inline]] inline void half_kick_and_drift(Vec3& x, Vec3& v, Vec3& w, const Vec3& f,
                                                       const Vec3& t, Real inv_mass,
                                                       Real inv_inertia, Real dt) {
  const Real kick_v = 0.5 * dt * inv_mass, kick_w = 0.5 * dt * inv_inertia;
  for (int a = 0; a < 3; ++a) {
    v[a] += kick_v * f[a];
    x[a] += dt * v[a];
    w[a] += kick_w * t[a];
  }
}

[[gnu::always_inline]] inline void half_kick(Vec3& v, Vec3& w, const Vec3& f, const Vec3& t,
                                             Real inv_mass, Real inv_inertia, Real dt) {
  const Real kick_v = 0.5 * dt * inv_mass, kick_w = 0.5 * dt * inv_inertia;
  for (int a = 0; a < 3; ++a) {
    v[a] += kick_v * f[a];
    w[a] += kick_w * t[a];
  }
}

}  // namespace gs::dem
