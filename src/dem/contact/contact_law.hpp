#pragma once
// The contact law of one touching contact, on the lanes of a lane set L (several bead pairs in
// the vectorised pair pass, dem/simd/pair_kernel_lanes.hpp; one contact, bead pair or wall, with
// lanes_scalar.hpp), assembled from the term kernels and specialised at compile time on the
// terms Model has (model_traits.hpp). With k_n = c_n sqrt(delta) (= 4/3 Y* sqrt(R* delta)):
//   F_n = k_n delta - gamma_n v_n                      (hertz_normal.hpp, viscoelastic_damping.hpp)
//   F_t: spring with history, Coulomb limit            (tangential_history.hpp), k_t = (6 G*/Y*)
//   k_n T_i = -lever_i n x F_t,  T_j = -lever_j n x F_t rolling CDT: T_i -= T_r,  T_j += T_r
//   (rolling_cdt.hpp)
// Plain data only (no Eigen, no library code), so that an instruction set's translation unit
// instantiates nothing another unit also instantiates.

#include "dem/contact/hertz_normal.hpp"
#include "dem/contact/lane_vector.hpp"
#include "dem/contact/rolling_cdt.hpp"
#include "dem/contact/tangential_history.hpp"
#include "dem/contact/viscoelastic_damping.hpp"

namespace gs::dem {

/// The material's constants of the law, broadcast to the lanes.
template <class L>
struct LawConstants {
  typename L::V dt;                        ///< time step of the history increment [s]
  typename L::V shear_to_normal;           ///< k_t / k_n = 6 G*/Y*
  typename L::V tangential_damping_ratio;  ///< gamma_t / gamma_n = sqrt(4 G*/Y*)
  typename L::V friction;                  ///< mu_s
  typename L::V rolling_friction;          ///< mu_r

  static LawConstants broadcast(Real dt, Real shear_to_normal, Real tangential_damping_ratio,
                                Real friction, Real rolling_friction) {
    return {L::set1(dt), L::set1(shear_to_normal), L::set1(tangential_damping_ratio),
            L::set1(friction), L::set1(rolling_friction)};
  }
};

/// One contact per lane. n points from the partner to i; v = v_i - v_partner (centres);
/// lever_i, lever_j = R - delta/2 (zero for a wall's side); the wall's spin is zero.
template <class L>
struct ContactLanes {
  V3<typename L::V> n;
  typename L::V overlap;  ///< delta > 0 where touching [m]
  V3<typename L::V> v, w_i, w_j;
  typename L::V lever_i, lever_j, rolling_lever;  ///< [m]
  typename L::V normal, damping;                  ///< c_n, c_d of the contact (mixing.hpp)
};

template <class L>
struct LawResult {
  V3<typename L::V> force;     ///< on i [N]
  V3<typename L::V> torque_i;  ///< [N m]
  V3<typename L::V> torque_j;  ///< [N m]
  typename L::V elastic;       ///< k_n delta [N]
  typename L::Mask slipping;   ///< lanes the Coulomb limit truncated (touching ones only)
};

/// The law on every lane; lanes outside `touching` give results the caller discards. xi is the
/// history (in/out; untouched without friction).
template <class L, class Model>
[[gnu::always_inline]] inline LawResult<L> contact_law(const LawConstants<L>& k,
                                                       typename L::Mask touching,
                                                       const ContactLanes<L>& c,
                                                       V3<typename L::V>& xi) {
  using V = typename L::V;
  const V zero = L::zero();
  const HertzTerm<L> hertz = hertz_term<L>(c.normal, c.overlap);
  const V v_n = dot3(c.v, c.n);
  V normal_force = hertz.force;
  V gamma_n = zero;
  if constexpr (Model::has_damping) {
    gamma_n = normal_damping<L>(c.damping, hertz.sqrt_delta);
    normal_force = normal_force - gamma_n * v_n;
  }
  // No lane slips unless the tangential term says so (0 > 0 is false in every lane).
  LawResult<L> out{scale3(normal_force, c.n),
                   {zero, zero, zero},
                   {zero, zero, zero},
                   hertz.force,
                   L::greater(zero, zero)};
  if constexpr (Model::has_friction) {
    const V3<V> v_t = sub3(c.v, scale3(v_n, c.n));
    const V3<V> v_t_rel =
        sub3(v_t, cross3(add3(scale3(c.lever_i, c.w_i), scale3(c.lever_j, c.w_j)), c.n));
    const V k_t = k.shear_to_normal * hertz.stiffness;
    const V3<V> f = tangential_history<L, Model::has_damping>(
        xi, v_t_rel, c.n, k.dt, k_t, k.tangential_damping_ratio * gamma_n, k.friction, normal_force,
        touching, out.slipping);
    out.force = add3(out.force, f);
    const V3<V> arm = cross3(c.n, f);
    out.torque_i = scale3(L::negate(c.lever_i), arm);
    out.torque_j = scale3(L::negate(c.lever_j), arm);
  }
  if constexpr (Model::has_rolling) {
    const V3<V> t_r = rolling_torque<L>(sub3(c.w_i, c.w_j), c.n, k.rolling_friction, hertz.force,
                                        c.rolling_lever);
    out.torque_i = sub3(out.torque_i, t_r);
    out.torque_j = add3(out.torque_j, t_r);
  }
  return out;
}

}  // namespace gs::dem
