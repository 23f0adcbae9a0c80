#pragma once
// Velocity Verlet for translation and rotation, split as LIGGGHTS' fix nve/sphere:
//   first half:  v += dt/2 F/m,  x += dt v,  w += dt/2 T/I     (before the force evaluation)
//   second half: v += dt/2 F/m,  w += dt/2 T/I                  (after it)
// The contact kernels see the half-step velocities, which is also what moved the positions.
// Spheres need no orientation for these contact laws, so none is integrated.

#include "core/types.hpp"

namespace gs::dem {

inline void half_kick_and_drift(Vec3& x, Vec3& v, Vec3& w, const Vec3& f, const Vec3& t,
                                Real inv_mass, Real inv_inertia, Real dt) {
  v += (0.5 * dt * inv_mass) * f;
  x += dt * v;
  w += (0.5 * dt * inv_inertia) * t;
}

inline void half_kick(Vec3& v, Vec3& w, const Vec3& f, const Vec3& t, Real inv_mass,
                      Real inv_inertia, Real dt) {
  v += (0.5 * dt * inv_mass) * f;
  w += (0.5 * dt * inv_inertia) * t;
}

}  // namespace gs::dem
