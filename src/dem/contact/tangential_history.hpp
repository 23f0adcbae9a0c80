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

#include "dem/contact/lane_vector.hpp"

namespace gs::dem {

/// Updates the histories xi of L's lanes in place and returns the tangential force on i. Lanes
/// outside `touching` are computed but never flagged slipping (their results are discarded);
/// `slipping` receives the lanes that truncated. With Damping false the sticking branch adds no
/// viscous term.
template <class L, bool Damping>
[[gnu::always_inline]] inline V3<typename L::V> tangential_history(
    V3<typename L::V>& xi, const V3<typename L::V>& v_t_rel, const V3<typename L::V>& n,
    typename L::V dt, typename L::V stiffness_t, typename L::V gamma_t, typename L::V friction,
    typename L::V normal_force, typename L::Mask touching, typename L::Mask& slipping) {
  using V = typename L::V;
  xi = add3(xi, scale3(dt, v_t_rel));
  xi = sub3(xi, scale3(dot3(xi, n), n));
  V3<V> f = scale3(L::negate(stiffness_t), xi);
  const V f_spring_sq = dot3(f, f);
  const V f_limit = friction * L::abs(normal_force);
  slipping = L::both(touching, L::greater(f_spring_sq, f_limit * f_limit));
  if (L::bits(slipping) != 0) {
    // Truncate to the Coulomb limit where slipping with a nonzero spring force.
    const typename L::Mask rescale = L::both(slipping, L::greater(f_spring_sq, L::zero()));
    const V3<V> f_slip = scale3(f_limit / L::sqrt(f_spring_sq), f);
    f = {L::select(rescale, f_slip.x, f.x), L::select(rescale, f_slip.y, f.y),
         L::select(rescale, f_slip.z, f.z)};
    const V3<V> xi_slip = {L::negate(f.x) / stiffness_t, L::negate(f.y) / stiffness_t,
                           L::negate(f.z) / stiffness_t};
    xi = {L::select(rescale, xi_slip.x, xi.x), L::select(rescale, xi_slip.y, xi.y),
          L::select(rescale, xi_slip.z, xi.z)};
  }
  if constexpr (Damping) {
    const V3<V> damped = sub3(f, scale3(gamma_t, v_t_rel));
    f = {L::select(slipping, f.x, damped.x), L::select(slipping, f.y, damped.y),
         L::select(slipping, f.z, damped.z)};
  }
  return f;
}

}  // namespace gs::dem
