#pragma once
// The pair pass, written once over a lane set L (lanes_avx2.hpp: 4 lanes, lanes_avx512.hpp: 8,
// lanes_scalar.hpp: 1): L::width candidates per step, their bead records loaded and transposed.
// Every lane does the same IEEE operations in the same order whatever
// the width, so all widths give the same bits for a candidate (tests/unit/dem/test_pair_kernel.cpp
// checks it). This file is the geometry, the loads and the stores; the law itself is
// dem/contact/contact_law.hpp, the one the walls use too.

#include <cstddef>
#include <cstdint>

#include "dem/contact/contact_law.hpp"
#include "dem/simd/pair_kernel_args.hpp"

namespace gs::dem {

/// Candidates [begin, end), L::width at a time (begin and end multiples of it, end at most the
/// padded size). Returns true if a touching overlap exceeds a.overlap_limit times the smaller
/// radius. Same results and fault rule as pair_range_scalar (pair_kernel.hpp). Coded: the
/// contact constants come from a.pair_table through a.pair_code (the same doubles).
template <class L, class Model, bool Coded>
[[gnu::always_inline]] inline bool pair_lanes(const PairKernelArgs& a, std::size_t begin,
                                              std::size_t end) {
  using V = typename L::V;
  using Mask = typename L::Mask;
  using V3 = dem::V3<V>;
  constexpr std::size_t W = L::width;
  const V zero = L::zero(), half = L::set1(0.5), one = L::set1(1.0);
  const V v_limit = L::set1(a.overlap_limit);
  const V box_x = L::set1(a.box_x), box_z = L::set1(a.box_z);
  const LawConstants<L> law = LawConstants<L>::broadcast(
      a.dt, a.shear_to_normal, a.tangential_damping_ratio, a.friction, a.rolling_friction);
  int fault_bits = 0;
  for (std::size_t t = begin; t < end; t += W) {
    const Real* row_i[W];
    const Real* row_j[W];
    for (std::size_t lane = 0; lane < W; ++lane) {
      row_i[lane] = a.beads[a.i[t + lane]].position;
      row_j[lane] = a.beads[a.j[t + lane]].position;
    }
    // The j beads are scattered over the bead records (the i beads stream in order, which the
    // hardware prefetcher follows): fetching them a few lane groups ahead hides their latency,
    // and across a thread boundary that of a line another core wrote. Measured +5 % at 1 and
    // +4 % at 2 threads (AVX2, 4100-bead bench, ten alternated pairs each).
    if (t + L::prefetch_ahead < end) {
      for (std::size_t lane = 0; lane < W; ++lane) {
        const PairBead* bead = a.beads + a.j[t + L::prefetch_ahead + lane];
        L::prefetch(bead);  // a 96-byte record spans at most two lines
        L::prefetch(reinterpret_cast<const char*>(bead) + sizeof(PairBead) - 1);
      }
    }
    V3 x_i, x_j;
    V r_i, r_j;
    L::load_rows(row_i, 0, x_i.x, x_i.y, x_i.z, r_i);
    L::load_rows(row_j, 0, x_j.x, x_j.y, x_j.z, r_j);
    // The image offset is exact (-L, +0 or L), so a fused multiply-add gives the same bits.
    const V3 d = {(x_i.x - x_j.x) + L::load_small(a.image_x + t) * box_x, (x_i.y - x_j.y) + zero,
                  (x_i.z - x_j.z) + L::load_small(a.image_z + t) * box_z};
    const V dist_sq = dot3(d, d);
    typename L::Code code{};
    if constexpr (Coded) code = L::load_code(a.pair_code + t);
    using Entries = const Real(PairTable::*)[PairTable::kEntries];
    const auto constant = [&](Entries entries, const Real* per_candidate) {
      if constexpr (Coded)
        return L::lookup(a.pair_table->*entries, code);
      else
        return L::load(per_candidate + t);
    };
    const V radius_sum = constant(&PairTable::radius_sum, a.radius_sum);
    // Not (>=), unordered true: a NaN distance counts as touching, as in the scalar pass.
    const Mask touching = L::not_greater_equal(dist_sq, radius_sum * radius_sum);
    const int touching_bits = L::bits(touching);
    if (touching_bits == 0) {
      // All open (common near the end of a list's life): the same results, written fast.
      if constexpr (Model::has_friction) {
        L::store(a.xi_x + t, zero);
        L::store(a.xi_y + t, zero);
        L::store(a.xi_z + t, zero);
      }
      L::store_sides(a.i_side + (t - a.i_side_first), nullptr, zero, zero, zero, zero, zero, zero);
      L::store_sides(a.j_side, a.j_slot + t, zero, zero, zero, zero, zero, zero);
      L::store_status(a.status + t, 0, 0);
      continue;
    }
    const V dist = L::sqrt(dist_sq);
    ContactLanes<L> c;
    c.overlap = radius_sum - dist;
    c.n = scale3(one / dist, d);
    L::load_row_difference(row_i, row_j, 4, c.v.x, c.v.y, c.v.z);
    c.w_i = c.w_j = {zero, zero, zero};
    if constexpr (Model::has_friction || Model::has_rolling) {
      V unused;
      L::load_rows(row_i, 8, c.w_i.x, c.w_i.y, c.w_i.z, unused);
      L::load_rows(row_j, 8, c.w_j.x, c.w_j.y, c.w_j.z, unused);
    }
    c.lever_i = r_i - half * c.overlap;
    c.lever_j = r_j - half * c.overlap;
    c.normal = constant(&PairTable::normal, a.normal);
    c.damping = zero;
    if constexpr (Model::has_damping) c.damping = constant(&PairTable::damping, a.damping);
    c.rolling_lever = zero;
    if constexpr (Model::has_rolling)
      c.rolling_lever = constant(&PairTable::rolling_lever, a.rolling_lever);
    V3 xi = {zero, zero, zero};
    if constexpr (Model::has_friction)
      xi = {L::load(a.xi_x + t), L::load(a.xi_y + t), L::load(a.xi_z + t)};
    // NaN in open lanes (the square root of a negative overlap), masked below.
    const LawResult<L> r = contact_law<L, Model>(law, touching, c, xi);
    if constexpr (Model::has_friction) {
      L::store(a.xi_x + t, L::keep(touching, xi.x));
      L::store(a.xi_y + t, L::keep(touching, xi.y));
      L::store(a.xi_z + t, L::keep(touching, xi.z));
    }
    const V3 &force = r.force, &torque_i = r.torque_i, &torque_j = r.torque_j;
    const int slipping_bits = L::bits(r.slipping);
    const V fx = L::keep(touching, force.x), fy = L::keep(touching, force.y),
            fz = L::keep(touching, force.z);
    L::store_sides(a.i_side + (t - a.i_side_first), nullptr, fx, fy, fz,
                   L::keep(touching, torque_i.x), L::keep(touching, torque_i.y),
                   L::keep(touching, torque_i.z));
    L::store_sides(a.j_side, a.j_slot + t, fx, fy, fz, L::keep(touching, L::negate(torque_j.x)),
                   L::keep(touching, L::negate(torque_j.y)),
                   L::keep(touching, L::negate(torque_j.z)));
    L::store_status(a.status + t, touching_bits, slipping_bits);
    const V smaller = L::min(r_i, r_j);
    fault_bits |= touching_bits & L::bits(L::greater(c.overlap, v_limit * smaller));
  }
  return fault_bits != 0;
}

}  // namespace gs::dem
