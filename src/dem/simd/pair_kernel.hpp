#pragma once
// The bead-bead pair pass over the thin contact list, in two implementations that compute the
// same contact law:
//
//  * pair_range_scalar: one candidate at a time through evaluate_contact (contact_model.hpp);
//    the reference, and the fallback where AVX2 is not available.
//  * pair_range_avx2: four candidates per step in AVX2 registers (CandidateLanes is the
//    structure-of-arrays layout it streams), bead records (PairBead) loaded and transposed.
//
// Per candidate t of pair (i, j) both evaluate, with d = x_i - x_j + image offset,
//   touching iff not (|d|^2 >= (r_i + r_j)^2);  otherwise every result is +0, xi = 0, open.
//   delta = r_i + r_j - |d|,  n = d / |d|,  lever_i,j = r_i,j - delta/2,  v = v_i - v_j
//   Hertz (hertz_normal.hpp):      k_n = c_n sqrt(delta),  F_el = k_n delta
//   damping (viscoelastic_damping.hpp, Damping only):
//                                  gamma_n = c_d delta^(1/4),  F_n = F_el - gamma_n (v . n)
//   tangential history (tangential_history.hpp, Friction only):
//     v_t,rel = v - (v . n) n - (lever_i w_i + lever_j w_j) x n
//     xi <- xi + v_t,rel dt,  xi <- xi - (xi . n) n,  F_t = -k_t xi,  k_t = (6 G*/Y*) k_n
//     slipping iff |F_t|^2 > (mu_s |F_n|)^2: F_t <- mu_s |F_n| F_t/|F_t| (if |F_t| > 0),
//       xi <- -F_t / k_t;  sticking (Damping only): F_t <- F_t - gamma_t v_t,rel,
//       gamma_t = sqrt(4 G*/Y*) gamma_n
//     T_i = -lever_i n x F_t,  T_j = -lever_j n x F_t
//   rolling CDT (rolling_cdt.hpp, Rolling only), w = w_i - w_j, applied only where |w| > 0:
//     T_r = (mu_r F_el R* / |w|) w,  T_r <- T_r - (T_r . n) n,  T_i -= T_r,  T_j += T_r
//   force on i: F_n n + F_t (j receives the negative).
// The results go to per-candidate arrays; the stepper sums them per bead in a fixed order, so
// neither the lane nor the thread that computed a candidate can change a bit of the state. Both
// implementations use the same operations in the same order; they may still differ by rounding
// where the compiler contracts a product and a sum into an FMA differently (C++ permits it).

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/types.hpp"
#include "dem/contact/contact_model.hpp"
#include "dem/material.hpp"
#include "dem/state/contacts.hpp"

#ifdef __AVX2__
#include <immintrin.h>
#endif

namespace gs::dem {

/// What the pair pass reads of one bead, in one record of three aligned 32-byte rows, so that a
/// candidate's two beads are six vector loads (transposed across the four lanes) instead of
/// twenty gathers. The pair pass ignores the fourth entry of the velocity and spin rows; the
/// stepper keeps the bead's inverse mass and inertia there, because during a run these records
/// are its state of the beads (dem/stepper.hpp) and its bead updates then read one record.
struct alignas(32) PairBead {
  Real position[3], radius;               ///< [m]
  Real velocity[3], inv_mass;             ///< [m/s], [1/kg]
  Real angular_velocity[3], inv_inertia;  ///< [rad/s], [1/(kg m^2)]
};

inline void pack_pair_bead(PairBead& b, const Vec3& x, const Vec3& v, const Vec3& w, Real r,
                           Real inv_mass = 0, Real inv_inertia = 0) {
  for (int a = 0; a < 3; ++a) {
    b.position[a] = x[a];
    b.velocity[a] = v[a];
    b.angular_velocity[a] = w[a];
  }
  b.radius = r;
  b.inv_mass = inv_mass;
  b.inv_inertia = inv_inertia;
}

/// The beads the pair pass reads, by slot.
struct PairParticles {
  const PairBead* beads;
};

/// Candidates [begin, end) one at a time. Returns true if a touching overlap exceeds
/// overlap_limit times the smaller radius.
template <class Model>
bool pair_range_scalar(const ContactConstants& c, Real dt, Real overlap_limit,
                       const PairParticles& p, CandidateLanes& l, std::size_t begin,
                       std::size_t end) {
  bool fault = false;
  for (std::size_t t = begin; t < end; ++t) {
    const Index i = l.i[t], j = l.j[t];
    const PairBead &b_i = p.beads[i], &b_j = p.beads[j];
    const Vec3 x_i(b_i.position), x_j(b_j.position);
    const Vec3 d = x_i - x_j + Vec3(l.offset_x[t], 0.0, l.offset_z[t]);
    const Real dist_sq = d.squaredNorm();
    const Real radius_sum = l.radius_sum[t];
    if (dist_sq >= radius_sum * radius_sum) {
      if constexpr (Model::has_friction) l.xi_x[t] = l.xi_y[t] = l.xi_z[t] = 0;
      l.status[t] = ContactStatus::open;
      l.force_x[t] = l.force_y[t] = l.force_z[t] = 0;
      l.torque_i_x[t] = l.torque_i_y[t] = l.torque_i_z[t] = 0;
      l.j_side[l.j_slot[t]] = JSideResult{};
      continue;
    }
    const Real dist = std::sqrt(dist_sq);
    const Real overlap = radius_sum - dist;
    const Vec3 normal = d * (1.0 / dist);
    const Real r_i = b_i.radius, r_j = b_j.radius;
    const ContactCoefficients cc{radius_sum, l.normal[t], l.damping[t], l.rolling_lever[t]};
    Vec3 xi(l.xi_x[t], l.xi_y[t], l.xi_z[t]);
    const ContactResult r =
        evaluate_contact<Model>(c, cc, dt, normal, overlap, Vec3(b_i.velocity) - Vec3(b_j.velocity),
                                Vec3(b_i.angular_velocity), Vec3(b_j.angular_velocity),
                                r_i - 0.5 * overlap, r_j - 0.5 * overlap, cc.rolling_lever, xi);
    if constexpr (Model::has_friction) {
      l.xi_x[t] = xi.x();
      l.xi_y[t] = xi.y();
      l.xi_z[t] = xi.z();
    }
    l.status[t] = r.status;
    l.force_x[t] = r.force.x();
    l.force_y[t] = r.force.y();
    l.force_z[t] = r.force.z();
    l.torque_i_x[t] = r.torque_i.x();
    l.torque_i_y[t] = r.torque_i.y();
    l.torque_i_z[t] = r.torque_i.z();
    JSideResult& js = l.j_side[l.j_slot[t]];
    for (int a = 0; a < 3; ++a) {
      js.force[a] = r.force[a];
      js.torque[a] = -r.torque_j[a];
    }
    if (overlap > overlap_limit * std::min(r_i, r_j)) fault = true;
  }
  return fault;
}

#ifdef __AVX2__

namespace simd_detail {

using V = __m256d;

inline V mul(V a, V b) {
  return _mm256_mul_pd(a, b);
}
inline V add(V a, V b) {
  return _mm256_add_pd(a, b);
}
inline V sub(V a, V b) {
  return _mm256_sub_pd(a, b);
}
inline V set1(Real x) {
  return _mm256_set1_pd(x);
}

struct V3 {
  V x, y, z;
};

/// Rows r0..r3 (one lane's record row each) to columns c0..c3 (one field across the lanes).
inline void transpose4(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
  const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
  const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
  c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}
inline V3 sub3(const V3& a, const V3& b) {
  return {sub(a.x, b.x), sub(a.y, b.y), sub(a.z, b.z)};
}
inline V3 add3(const V3& a, const V3& b) {
  return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)};
}
inline V3 scale3(V s, const V3& a) {
  return {mul(s, a.x), mul(s, a.y), mul(s, a.z)};
}
/// Same association as Eigen's dot / squaredNorm for three terms: (a.x b.x + a.y b.y) + a.z b.z.
inline V dot3(const V3& a, const V3& b) {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}
inline V3 cross3(const V3& a, const V3& b) {
  return {sub(mul(a.y, b.z), mul(a.z, b.y)), sub(mul(a.z, b.x), mul(a.x, b.z)),
          sub(mul(a.x, b.y), mul(a.y, b.x))};
}
/// mask ? a : b, per lane.
inline V select(V mask, V a, V b) {
  return _mm256_blendv_pd(b, a, mask);
}
inline V3 select3(V mask, const V3& a, const V3& b) {
  return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}
/// a where mask, +0 elsewhere.
inline V keep(V mask, V a) {
  return _mm256_and_pd(mask, a);
}
inline V negate(V a) {
  return _mm256_xor_pd(a, set1(-0.0));
}

/// The JSideResult records of four candidates from the lanes of (force, torque), to
/// records[slot[0..3]]: two 4x4 transposes, so that each record is written as two aligned
/// 32-byte halves of its own cache line.
inline void store_j_side(JSideResult* records, const Index* slot, const V3& force,
                         const V3& torque) {
  const V zero = _mm256_setzero_pd();
  V first[4], second[4];
  transpose4(force.x, force.y, force.z, torque.x, first[0], first[1], first[2], first[3]);
  transpose4(torque.y, torque.z, zero, zero, second[0], second[1], second[2], second[3]);
  for (int lane = 0; lane < 4; ++lane) {
    // The record as eight doubles: force[0..2], torque[0] | torque[1..2], unused.
    Real* record = reinterpret_cast<Real*>(records + slot[lane]);
    _mm256_store_pd(record, first[lane]);
    _mm256_store_pd(record + 4, second[lane]);
  }
}

}  // namespace simd_detail

/// Candidates ahead of the current lane group whose j beads are prefetched (a multiple of kLanes).
inline constexpr std::size_t kPrefetchAhead = 24;

/// Candidates [begin, end) four at a time; begin and end are multiples of CandidateLanes::kLanes
/// (end at most padded_size()). Same results and fault rule as pair_range_scalar.
template <class Model>
bool pair_range_avx2(const ContactConstants& c, Real dt, Real overlap_limit, const PairParticles& p,
                     CandidateLanes& l, std::size_t begin, std::size_t end) {
  using namespace simd_detail;
  const V zero = _mm256_setzero_pd(), half = set1(0.5), one = set1(1.0);
  const V v_dt = set1(dt), v_limit = set1(overlap_limit);
  const V shear_to_normal = set1(c.shear_to_normal);
  const V tangential_damping_ratio = set1(c.tangential_damping_ratio);
  const V friction = set1(c.friction), rolling_friction = set1(c.rolling_friction);
  const V abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  int fault_bits = 0;
  for (std::size_t t = begin; t < end; t += CandidateLanes::kLanes) {
    const Real* row_i[4];
    const Real* row_j[4];
    for (std::size_t lane = 0; lane < CandidateLanes::kLanes; ++lane) {
      row_i[lane] = p.beads[l.i[t + lane]].position;
      row_j[lane] = p.beads[l.j[t + lane]].position;
    }
    // The j beads are scattered over the bead records (the i beads stream in order, which the
    // hardware prefetcher follows): fetching them a few lane groups ahead hides their latency,
    // and across a thread boundary that of a line another core wrote. Measured +5 % at 1 and
    // +4 % at 2 threads (4100-bead bench, ten alternated pairs each).
    if (t + kPrefetchAhead < end) {
      for (std::size_t lane = 0; lane < CandidateLanes::kLanes; ++lane) {
        const char* bead = reinterpret_cast<const char*>(p.beads + l.j[t + kPrefetchAhead + lane]);
        _mm_prefetch(bead, _MM_HINT_T0);  // a 96-byte record spans at most two lines
        _mm_prefetch(bead + sizeof(PairBead) - 1, _MM_HINT_T0);
      }
    }
    V3 x_i, x_j;
    V r_i, r_j;
    transpose4(_mm256_load_pd(row_i[0]), _mm256_load_pd(row_i[1]), _mm256_load_pd(row_i[2]),
               _mm256_load_pd(row_i[3]), x_i.x, x_i.y, x_i.z, r_i);
    transpose4(_mm256_load_pd(row_j[0]), _mm256_load_pd(row_j[1]), _mm256_load_pd(row_j[2]),
               _mm256_load_pd(row_j[3]), x_j.x, x_j.y, x_j.z, r_j);
    const V3 d = {add(sub(x_i.x, x_j.x), _mm256_loadu_pd(l.offset_x.data() + t)),
                  add(sub(x_i.y, x_j.y), zero),
                  add(sub(x_i.z, x_j.z), _mm256_loadu_pd(l.offset_z.data() + t))};
    const V dist_sq = dot3(d, d);
    const V radius_sum = _mm256_loadu_pd(l.radius_sum.data() + t);
    // Not (>=), unordered true: a NaN distance counts as touching, as in the scalar pass.
    const V touching = _mm256_cmp_pd(dist_sq, mul(radius_sum, radius_sum), _CMP_NGE_UQ);
    const int touching_bits = _mm256_movemask_pd(touching);
    if (touching_bits == 0) {
      // All four open (common near the end of a list's life): the same results, written fast.
      if constexpr (Model::has_friction) {
        _mm256_storeu_pd(l.xi_x.data() + t, zero);
        _mm256_storeu_pd(l.xi_y.data() + t, zero);
        _mm256_storeu_pd(l.xi_z.data() + t, zero);
      }
      for (Real* out : {l.force_x.data(), l.force_y.data(), l.force_z.data(), l.torque_i_x.data(),
                        l.torque_i_y.data(), l.torque_i_z.data()})
        _mm256_storeu_pd(out + t, zero);
      store_j_side(l.j_side.data(), l.j_slot.data() + t, {zero, zero, zero}, {zero, zero, zero});
      for (std::size_t lane = 0; lane < CandidateLanes::kLanes; ++lane)
        l.status[t + lane] = ContactStatus::open;
      continue;
    }
    const V dist = _mm256_sqrt_pd(dist_sq);
    const V overlap = sub(radius_sum, dist);
    const V3 n = scale3(_mm256_div_pd(one, dist), d);
    // v_i - v_j per lane before the transpose: the same subtractions, one transpose fewer.
    V3 v;
    {
      V unused;
      transpose4(sub(_mm256_load_pd(row_i[0] + 4), _mm256_load_pd(row_j[0] + 4)),
                 sub(_mm256_load_pd(row_i[1] + 4), _mm256_load_pd(row_j[1] + 4)),
                 sub(_mm256_load_pd(row_i[2] + 4), _mm256_load_pd(row_j[2] + 4)),
                 sub(_mm256_load_pd(row_i[3] + 4), _mm256_load_pd(row_j[3] + 4)), v.x, v.y, v.z,
                 unused);
    }

    // Hertz: k_n = c_n sqrt(delta), F_el = k_n delta (NaN in open lanes, masked below).
    const V sqrt_delta = _mm256_sqrt_pd(overlap);
    const V stiffness = mul(_mm256_loadu_pd(l.normal.data() + t), sqrt_delta);
    const V elastic = mul(stiffness, overlap);
    const V v_n = dot3(v, n);
    V normal_force = elastic;
    V gamma_n = zero;
    if constexpr (Model::has_damping) {
      gamma_n = mul(_mm256_loadu_pd(l.damping.data() + t), _mm256_sqrt_pd(sqrt_delta));
      normal_force = sub(normal_force, mul(gamma_n, v_n));
    }
    V3 force = scale3(normal_force, n);
    V3 torque_i = {zero, zero, zero}, torque_j = {zero, zero, zero};
    int slipping_bits = 0;

    V3 w_i{}, w_j{};
    if constexpr (Model::has_friction || Model::has_rolling) {
      V unused;
      transpose4(_mm256_load_pd(row_i[0] + 8), _mm256_load_pd(row_i[1] + 8),
                 _mm256_load_pd(row_i[2] + 8), _mm256_load_pd(row_i[3] + 8), w_i.x, w_i.y, w_i.z,
                 unused);
      transpose4(_mm256_load_pd(row_j[0] + 8), _mm256_load_pd(row_j[1] + 8),
                 _mm256_load_pd(row_j[2] + 8), _mm256_load_pd(row_j[3] + 8), w_j.x, w_j.y, w_j.z,
                 unused);
    }
    if constexpr (Model::has_friction) {
      const V lever_i = sub(r_i, mul(half, overlap)), lever_j = sub(r_j, mul(half, overlap));
      const V3 v_t = sub3(v, scale3(v_n, n));
      const V3 v_t_rel = sub3(v_t, cross3(add3(scale3(lever_i, w_i), scale3(lever_j, w_j)), n));
      const V k_t = mul(shear_to_normal, stiffness);
      V3 xi = {_mm256_loadu_pd(l.xi_x.data() + t), _mm256_loadu_pd(l.xi_y.data() + t),
               _mm256_loadu_pd(l.xi_z.data() + t)};
      xi = add3(xi, scale3(v_dt, v_t_rel));
      xi = sub3(xi, scale3(dot3(xi, n), n));
      V3 f = scale3(negate(k_t), xi);
      const V f_spring_sq = dot3(f, f);
      const V f_limit = mul(friction, _mm256_and_pd(normal_force, abs_mask));
      const V slipping =
          _mm256_and_pd(touching, _mm256_cmp_pd(f_spring_sq, mul(f_limit, f_limit), _CMP_GT_OQ));
      slipping_bits = _mm256_movemask_pd(slipping);
      if (slipping_bits != 0) {
        // Truncate to the Coulomb limit where slipping with a nonzero spring force.
        const V rescale = _mm256_and_pd(slipping, _mm256_cmp_pd(f_spring_sq, zero, _CMP_GT_OQ));
        const V3 f_slip = scale3(_mm256_div_pd(f_limit, _mm256_sqrt_pd(f_spring_sq)), f);
        f = select3(rescale, f_slip, f);
        const V3 xi_slip = {_mm256_div_pd(negate(f.x), k_t), _mm256_div_pd(negate(f.y), k_t),
                            _mm256_div_pd(negate(f.z), k_t)};
        xi = select3(rescale, xi_slip, xi);
      }
      if constexpr (Model::has_damping) {
        const V gamma_t = mul(tangential_damping_ratio, gamma_n);
        f = select3(slipping, f, sub3(f, scale3(gamma_t, v_t_rel)));
      }
      _mm256_storeu_pd(l.xi_x.data() + t, keep(touching, xi.x));
      _mm256_storeu_pd(l.xi_y.data() + t, keep(touching, xi.y));
      _mm256_storeu_pd(l.xi_z.data() + t, keep(touching, xi.z));
      force = add3(force, f);
      const V3 arm = cross3(n, f);
      torque_i = scale3(negate(lever_i), arm);
      torque_j = scale3(negate(lever_j), arm);
    }
    if constexpr (Model::has_rolling) {
      const V3 w = sub3(w_i, w_j);
      const V spin = _mm256_sqrt_pd(dot3(w, w));
      const V spinning = _mm256_cmp_pd(spin, zero, _CMP_GT_OQ);
      const V lever = _mm256_loadu_pd(l.rolling_lever.data() + t);
      const V s = _mm256_div_pd(mul(mul(rolling_friction, elastic), lever), spin);
      V3 t_r = scale3(s, w);
      t_r = sub3(t_r, scale3(dot3(t_r, n), n));
      // Where the spin is zero the scalar kernel adds an exact zero torque.
      t_r = {keep(spinning, t_r.x), keep(spinning, t_r.y), keep(spinning, t_r.z)};
      torque_i = sub3(torque_i, t_r);
      torque_j = add3(torque_j, t_r);
    }
    _mm256_storeu_pd(l.force_x.data() + t, keep(touching, force.x));
    _mm256_storeu_pd(l.force_y.data() + t, keep(touching, force.y));
    _mm256_storeu_pd(l.force_z.data() + t, keep(touching, force.z));
    _mm256_storeu_pd(l.torque_i_x.data() + t, keep(touching, torque_i.x));
    _mm256_storeu_pd(l.torque_i_y.data() + t, keep(touching, torque_i.y));
    _mm256_storeu_pd(l.torque_i_z.data() + t, keep(touching, torque_i.z));
    store_j_side(l.j_side.data(), l.j_slot.data() + t,
                 {keep(touching, force.x), keep(touching, force.y), keep(touching, force.z)},
                 {keep(touching, negate(torque_j.x)), keep(touching, negate(torque_j.y)),
                  keep(touching, negate(torque_j.z))});
    for (std::size_t lane = 0; lane < CandidateLanes::kLanes; ++lane) {
      const int bit = 1 << lane;
      l.status[t + lane] = !(touching_bits & bit)  ? ContactStatus::open
                           : (slipping_bits & bit) ? ContactStatus::slipping
                                                   : ContactStatus::sticking;
    }
    const V smaller = _mm256_min_pd(r_i, r_j);
    fault_bits |= touching_bits &
                  _mm256_movemask_pd(_mm256_cmp_pd(overlap, mul(v_limit, smaller), _CMP_GT_OQ));
  }
  return fault_bits != 0;
}

#endif  // __AVX2__

/// The pair pass over candidates [begin, end), begin a multiple of CandidateLanes::kLanes and end
/// a multiple or the padded size: AVX2 where compiled in, the scalar pass otherwise.
template <class Model>
bool pair_range(const ContactConstants& c, Real dt, Real overlap_limit, const PairParticles& p,
                CandidateLanes& l, std::size_t begin, std::size_t end) {
#ifdef __AVX2__
  return pair_range_avx2<Model>(c, dt, overlap_limit, p, l, begin, end);
#else
  return pair_range_scalar<Model>(c, dt, overlap_limit, p, l, begin, end);
#endif
}

}  // namespace gs::dem
