#pragma once
// Mindlin-type tangential spring with history and Coulomb truncation (paper Eq. 1, Mindlin;
// LIGGGHTS tangential_model history).
//
//   xi <- xi + v_t,rel dt,  then  xi <- xi - (xi . n) n      (projection, no length rescaling)
//   F_t = -k_t xi,  k_t = 8 G* sqrt(R* delta)                  [N]
//   if |F_t| > mu_s |F_n|:  F_t <- mu_s |F_n| F_t / |F_t|,  xi <- -F_t / k_t   (slipping)
//   else:                   F_t <- F_t - gamma_t v_t,rel                       (sticking)
//
// F_n includes its damping part. The paper prints k_t delta_n delta_t with k_t = 8 G sqrt(R*),
// which drops the square root on delta_n; we follow the reference (k_t = 8 G* sqrt(R* delta)).
// v_t,rel is the relative tangential velocity at the contact point with lever arms R - delta/2,
// evaluated from the half-step velocities that also moved the positions (velocity Verlet).

#include <cmath>

#include "core/types.hpp"

namespace gs::dem {

struct TangentialResult {
  Vec3 force;     ///< on bead i [N]
  bool slipping;  ///< the Coulomb limit truncated the spring (the slipping contact ratio's event)
};

/// Updates the history xi in place and returns the tangential force on i.
/// With Damping false the sticking branch adds no viscous term.
template <bool Damping>
inline TangentialResult tangential_history(Vec3& xi, const Vec3& v_t_rel, const Vec3& n, Real dt,
                                           Real stiffness_t, Real gamma_t, Real friction,
                                           Real normal_force) {
  xi += v_t_rel * dt;
  xi -= xi.dot(n) * n;
  Vec3 f = -stiffness_t * xi;
  const Real f_spring_sq = f.squaredNorm();
  const Real f_limit = friction * std::abs(normal_force);
  if (f_spring_sq > f_limit * f_limit) {
    if (f_spring_sq > 0) {
      f *= f_limit / std::sqrt(f_spring_sq);
      xi = -f / stiffness_t;
    }
    return {f, true};
  }
  if constexpr (Damping) f -= gamma_t * v_t_rel;
  return {f, false};
}

}  // namespace gs::dem
