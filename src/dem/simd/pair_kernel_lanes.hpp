#pragma once
// The pair pass, written once over a lane set L (lanes_avx2.hpp: 4 lanes, lanes_avx512.hpp: 8,
// lanes_scalar.hpp: 1): L::width candidates per step, their bead records loaded and transposed.
// Every lane does the same IEEE operations in the same order whatever the width, so all widths
// give the same bits for a candidate (tests/unit/dem/test_pair_kernel.cpp checks it); what the
// contact law is, is in pair_kernel.hpp.

#include <cstddef>
#include <cstdint>

#include "dem/simd/pair_kernel_args.hpp"

namespace gs::dem::lanes_detail {

template <class V>
struct V3 {
  V x, y, z;
};
template <class V>
[[gnu::always_inline]] inline V3<V> sub3(const V3<V>& a, const V3<V>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[gnu::always_inline]] inline V3<V> add3(const V3<V>& a, const V3<V>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[gnu::always_inline]] inline V3<V> scale3(V s, const V3<V>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
/// Same association as Eigen's dot / squaredNorm for three terms: (a.x b.x + a.y b.y) + a.z b.z.
template <class V>
[[gnu::always_inline]] inline V dot3(const V3<V>& a, const V3<V>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <class V>
[[gnu::always_inline]] inline V3<V> cross3(const V3<V>& a, const V3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace gs::dem::lanes_detail

namespace gs::dem {

/// Candidates [begin, end), L::width at a time (begin and end multiples of it, end at most the
/// padded size). Returns true if a touching overlap exceeds a.overlap_limit times the smaller
/// radius. Same results and fault rule as pair_range_scalar (pair_kernel.hpp).
template <class L, class Model>
[[gnu::always_inline]] inline bool pair_lanes(const PairKernelArgs& a, std::size_t begin,
                                              std::size_t end) {
  using namespace lanes_detail;
  using V = typename L::V;
  using Mask = typename L::Mask;
  using V3 = lanes_detail::V3<V>;
  constexpr std::size_t W = L::width;
  const V zero = L::zero(), half = L::set1(0.5), one = L::set1(1.0);
  const V v_dt = L::set1(a.dt), v_limit = L::set1(a.overlap_limit);
  const V shear_to_normal = L::set1(a.shear_to_normal);
  const V tangential_damping_ratio = L::set1(a.tangential_damping_ratio);
  const V friction = L::set1(a.friction), rolling_friction = L::set1(a.rolling_friction);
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
    const V3 d = {(x_i.x - x_j.x) + L::load(a.offset_x + t), (x_i.y - x_j.y) + zero,
                  (x_i.z - x_j.z) + L::load(a.offset_z + t)};
    const V dist_sq = dot3(d, d);
    const V radius_sum = L::load(a.radius_sum + t);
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
      L::store_sides(a.i_side + t, nullptr, zero, zero, zero, zero, zero, zero);
      L::store_sides(a.j_side, a.j_slot + t, zero, zero, zero, zero, zero, zero);
      L::store_status(a.status + t, 0, 0);
      continue;
    }
    const V dist = L::sqrt(dist_sq);
    const V overlap = radius_sum - dist;
    const V3 n = scale3(one / dist, d);
    V3 v;
    L::load_row_difference(row_i, row_j, 4, v.x, v.y, v.z);

    // Hertz: k_n = c_n sqrt(delta), F_el = k_n delta (NaN in open lanes, masked below).
    const V sqrt_delta = L::sqrt(overlap);
    const V stiffness = L::load(a.normal + t) * sqrt_delta;
    const V elastic = stiffness * overlap;
    const V v_n = dot3(v, n);
    V normal_force = elastic;
    V gamma_n = zero;
    if constexpr (Model::has_damping) {
      gamma_n = L::load(a.damping + t) * L::sqrt(sqrt_delta);
      normal_force = normal_force - gamma_n * v_n;
    }
    V3 force = scale3(normal_force, n);
    V3 torque_i = {zero, zero, zero}, torque_j = {zero, zero, zero};
    int slipping_bits = 0;

    V3 w_i{}, w_j{};
    if constexpr (Model::has_friction || Model::has_rolling) {
      V unused;
      L::load_rows(row_i, 8, w_i.x, w_i.y, w_i.z, unused);
      L::load_rows(row_j, 8, w_j.x, w_j.y, w_j.z, unused);
    }
    if constexpr (Model::has_friction) {
      const V lever_i = r_i - half * overlap, lever_j = r_j - half * overlap;
      const V3 v_t = sub3(v, scale3(v_n, n));
      const V3 v_t_rel = sub3(v_t, cross3(add3(scale3(lever_i, w_i), scale3(lever_j, w_j)), n));
      const V k_t = shear_to_normal * stiffness;
      V3 xi = {L::load(a.xi_x + t), L::load(a.xi_y + t), L::load(a.xi_z + t)};
      xi = add3(xi, scale3(v_dt, v_t_rel));
      xi = sub3(xi, scale3(dot3(xi, n), n));
      V3 f = scale3(L::negate(k_t), xi);
      const V f_spring_sq = dot3(f, f);
      const V f_limit = friction * L::abs(normal_force);
      const Mask slipping = L::both(touching, L::greater(f_spring_sq, f_limit * f_limit));
      slipping_bits = L::bits(slipping);
      if (slipping_bits != 0) {
        // Truncate to the Coulomb limit where slipping with a nonzero spring force.
        const Mask rescale = L::both(slipping, L::greater(f_spring_sq, zero));
        const V3 f_slip = scale3(f_limit / L::sqrt(f_spring_sq), f);
        f = {L::select(rescale, f_slip.x, f.x), L::select(rescale, f_slip.y, f.y),
             L::select(rescale, f_slip.z, f.z)};
        const V3 xi_slip = {L::negate(f.x) / k_t, L::negate(f.y) / k_t, L::negate(f.z) / k_t};
        xi = {L::select(rescale, xi_slip.x, xi.x), L::select(rescale, xi_slip.y, xi.y),
              L::select(rescale, xi_slip.z, xi.z)};
      }
      if constexpr (Model::has_damping) {
        const V gamma_t = tangential_damping_ratio * gamma_n;
        const V3 damped = sub3(f, scale3(gamma_t, v_t_rel));
        f = {L::select(slipping, f.x, damped.x), L::select(slipping, f.y, damped.y),
             L::select(slipping, f.z, damped.z)};
      }
      L::store(a.xi_x + t, L::keep(touching, xi.x));
      L::store(a.xi_y + t, L::keep(touching, xi.y));
      L::store(a.xi_z + t, L::keep(touching, xi.z));
      force = add3(force, f);
      const V3 arm = cross3(n, f);
      torque_i = scale3(L::negate(lever_i), arm);
      torque_j = scale3(L::negate(lever_j), arm);
    }
    if constexpr (Model::has_rolling) {
      const V3 w = sub3(w_i, w_j);
      const V spin = L::sqrt(dot3(w, w));
      const Mask spinning = L::greater(spin, zero);
      const V lever = L::load(a.rolling_lever + t);
      const V s = (rolling_friction * elastic) * lever / spin;
      V3 t_r = scale3(s, w);
      t_r = sub3(t_r, scale3(dot3(t_r, n), n));
      // Where the spin is zero the scalar kernel adds an exact zero torque.
      t_r = {L::keep(spinning, t_r.x), L::keep(spinning, t_r.y), L::keep(spinning, t_r.z)};
      torque_i = sub3(torque_i, t_r);
      torque_j = add3(torque_j, t_r);
    }
    const V fx = L::keep(touching, force.x), fy = L::keep(touching, force.y),
            fz = L::keep(touching, force.z);
    L::store_sides(a.i_side + t, nullptr, fx, fy, fz, L::keep(touching, torque_i.x),
                   L::keep(touching, torque_i.y), L::keep(touching, torque_i.z));
    L::store_sides(a.j_side, a.j_slot + t, fx, fy, fz, L::keep(touching, L::negate(torque_j.x)),
                   L::keep(touching, L::negate(torque_j.y)),
                   L::keep(touching, L::negate(torque_j.z)));
    L::store_status(a.status + t, touching_bits, slipping_bits);
    const V smaller = L::min(r_i, r_j);
    fault_bits |= touching_bits & L::bits(L::greater(overlap, v_limit * smaller));
  }
  return fault_bits != 0;
}

}  // namespace gs::dem
