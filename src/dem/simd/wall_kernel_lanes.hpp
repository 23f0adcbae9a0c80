#pragma once
// The wall pass, written once over a lane set L (as pair_kernel_lanes.hpp): L::width bead-wall
// contacts of a WallBatch per step, through the law of dem/contact/contact_law.hpp with the
// inputs evaluate_contact (dem/contact/contact_model.hpp) gives one wall contact, so that every
// width gives the bits of that one-contact form (tests/unit/dem/test_wall_kernel.cpp).

#include <cstddef>

#include "dem/contact/contact_law.hpp"
#include "dem/simd/wall_batch.hpp"

namespace gs::dem {

/// Contacts [0, b.count) of b, padded to a whole lane group (WallBatch::pad).
template <class L, class Model>
[[gnu::always_inline]] inline void wall_lanes(const WallLawArgs& a, WallBatch& b) {
  using V = typename L::V;
  constexpr std::size_t W = L::width;
  const V zero = L::zero(), half = L::set1(0.5);
  const LawConstants<L> law = LawConstants<L>::broadcast(
      a.dt, a.shear_to_normal, a.tangential_damping_ratio, a.friction, a.rolling_friction);
  const V n_y = L::set1(a.n_y);
  for (std::size_t t = 0; t < b.count; t += W) {
    ContactLanes<L> c;
    c.n = {zero, n_y, zero};
    c.overlap = L::load(b.overlap + t);
    c.v = {L::load(b.v_x + t), L::load(b.v_y + t), L::load(b.v_z + t)};
    c.w_i = {L::load(b.w_x + t), L::load(b.w_y + t), L::load(b.w_z + t)};
    c.w_j = {zero, zero, zero};
    const V radius = L::load(b.radius + t);
    c.lever_i = radius - half * c.overlap;
    c.lever_j = zero;
    c.rolling_lever = radius;
    c.normal = L::load(b.normal + t);
    c.damping = L::load(b.damping + t);
    V3<V> xi = {zero, zero, zero};
    if constexpr (Model::has_friction)
      xi = {L::load(b.xi_x + t), L::load(b.xi_y + t), L::load(b.xi_z + t)};
    const LawResult<L> r = contact_law<L, Model>(law, L::all(), c, xi);
    if constexpr (Model::has_friction) {
      L::store(b.xi_x + t, xi.x);
      L::store(b.xi_y + t, xi.y);
      L::store(b.xi_z + t, xi.z);
    }
    L::store(b.force_x + t, r.force.x);
    L::store(b.force_y + t, r.force.y);
    L::store(b.force_z + t, r.force.z);
    L::store(b.torque_x + t, r.torque_i.x);
    L::store(b.torque_y + t, r.torque_i.y);
    L::store(b.torque_z + t, r.torque_i.z);
    const int slipping = L::bits(r.slipping);
    for (std::size_t lane = 0; lane < W; ++lane)
      b.slipping[t + lane] = std::uint8_t((slipping >> lane) & 1);
  }
}

}  // namespace gs::dem
