#pragma once
// The full contact law, assembled from the term kernels and specialised at compile time on the
// terms a scene uses, so that an unused term costs nothing in the hot loop (the runtime choice is
// made once per run, in the stepper, by std::visit over ModelVariant).

#include <cmath>
#include <variant>

#include "core/types.hpp"
#include "dem/contact/hertz_normal.hpp"
#include "dem/contact/model_traits.hpp"
#include "dem/contact/rolling_cdt.hpp"
#include "dem/contact/tangential_history.hpp"
#include "dem/contact/viscoelastic_damping.hpp"
#include "dem/material.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

using ModelVariant =
    std::variant<ContactModel<true, true, true>, ContactModel<true, true, false>,
                 ContactModel<true, false, true>, ContactModel<true, false, false>,
                 ContactModel<false, true, true>, ContactModel<false, true, false>,
                 ContactModel<false, false, true>, ContactModel<false, false, false>>;

/// Picks the specialisation for a material: a term is compiled out when its coefficient is zero.
ModelVariant select_model(const ContactConstants& c);

struct ContactResult {
  Vec3 force;     ///< on i [N]
  Vec3 torque_i;  ///< [N m]
  Vec3 torque_j;  ///< [N m]
  ContactStatus status;
};

/// One touching contact. n points from the partner to i; v_rel = v_i - v_partner (centres);
/// lever_i, lever_j = R - delta/2; rolling_lever per rolling_cdt.hpp; xi is the history (in/out).
/// With k = cc.normal sqrt(delta) (= 4/3 Y* sqrt(R* delta)):
///   F_n = k delta - gamma_n v_n,  gamma_n = cc.damping delta^(1/4)  (= -2 sqrt(5/6) beta
///   sqrt(S_n m*)), k_t = (6 G*/Y*) k (= 8 G* sqrt(R* delta)), gamma_t = sqrt(4 G*/Y*) gamma_n.
/// For a wall the partner's spin is zero and torque_j is meaningless.
template <class Model>
inline ContactResult evaluate_contact(const ContactConstants& c, const ContactCoefficients& cc,
                                      Real dt, const Vec3& n, Real overlap, const Vec3& v_rel,
                                      const Vec3& omega_i, const Vec3& omega_j, Real lever_i,
                                      Real lever_j, Real rolling_lever, Vec3& xi) {
  const HertzNormal hertz = hertz_normal_from_coefficient(cc.normal, overlap);
  const Real v_n = v_rel.dot(n);
  Real normal_force = hertz.force;
  Real gamma_n = 0;
  if constexpr (Model::has_damping) {
    gamma_n = cc.damping * std::sqrt(hertz.sqrt_r_delta);
    normal_force -= gamma_n * v_n;
  }
  ContactResult out{normal_force * n, Vec3::Zero(), Vec3::Zero(), ContactStatus::sticking};

  if constexpr (Model::has_friction) {
    const Vec3 v_t = v_rel - v_n * n;
    const Vec3 v_t_rel = v_t - (lever_i * omega_i + lever_j * omega_j).cross(n);
    const Real k_t = c.shear_to_normal * hertz.stiffness;
    const Real gamma_t = c.tangential_damping_ratio * gamma_n;
    const TangentialResult t = tangential_history<Model::has_damping>(
        xi, v_t_rel, n, dt, k_t, gamma_t, c.friction, normal_force);
    out.force += t.force;
    const Vec3 arm = n.cross(t.force);
    out.torque_i = -lever_i * arm;
    out.torque_j = -lever_j * arm;
    if (t.slipping) out.status = ContactStatus::slipping;
  }
  if constexpr (Model::has_rolling) {
    const Vec3 t_r =
        rolling_torque(omega_i - omega_j, n, c.rolling_friction, hertz.force, rolling_lever);
    out.torque_i -= t_r;
    out.torque_j += t_r;
  }
  return out;
}

}  // namespace gs::dem
