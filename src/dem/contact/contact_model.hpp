#pragma once
// Which specialisation of the contact law (contact_law.hpp) a scene runs: a term that is off is
// compiled out, so that it costs nothing in the hot loop (the choice is made once per run, in the
// stepper, by std::visit over ModelVariant); and the law on one contact held in Eigen vectors.

#include <cmath>
#include <variant>

#include "core/types.hpp"
#include "dem/contact/contact_law.hpp"
#include "dem/contact/model_traits.hpp"
#include "dem/material.hpp"
#include "dem/simd/lanes_scalar.hpp"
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

/// One touching contact held in Eigen vectors: the reference of the wall pass
/// (dem/simd/wall_kernel_lanes.hpp), and tests. It is the law of
/// contact_law.hpp on the one-lane set of the bead pairs' fallback pass (ScalarLanes), so that it
/// rounds as every pair pass does: the same inputs give the same bits as a bead pair. n points from
/// the partner to i; v_rel = v_i
/// - v_partner (centres); lever_i, lever_j = R - delta/2; rolling_lever per rolling_cdt.hpp; xi is
/// the history (in/out). For a wall the partner's spin is zero and torque_j is meaningless.
template <class Model>
inline ContactResult evaluate_contact(const ContactConstants& c, const ContactCoefficients& cc,
                                      Real dt, const Vec3& n, Real overlap, const Vec3& v_rel,
                                      const Vec3& omega_i, const Vec3& omega_j, Real lever_i,
                                      Real lever_j, Real rolling_lever, Vec3& xi) {
  using L = ScalarLanes;
  using V = L::V;
  const auto lanes = [](const Vec3& a) {
    return V3<V>{L::set1(a.x()), L::set1(a.y()), L::set1(a.z())};
  };
  const auto vec = [](const V3<V>& a) { return Vec3(a.x[0], a.y[0], a.z[0]); };
  const LawConstants<L> k = LawConstants<L>::broadcast(
      dt, c.shear_to_normal, c.tangential_damping_ratio, c.friction, c.rolling_friction);
  const ContactLanes<L> contact{lanes(n),           L::set1(overlap),       lanes(v_rel),
                                lanes(omega_i),     lanes(omega_j),         L::set1(lever_i),
                                L::set1(lever_j),   L::set1(rolling_lever), L::set1(cc.normal),
                                L::set1(cc.damping)};
  V3<V> history = lanes(xi);
  const LawResult<L> r = contact_law<L, Model>(k, L::all(), contact, history);
  if constexpr (Model::has_friction) xi = vec(history);
  return {vec(r.force), vec(r.torque_i), vec(r.torque_j),
          L::bits(r.slipping) ? ContactStatus::slipping : ContactStatus::sticking};
}

}  // namespace gs::dem
