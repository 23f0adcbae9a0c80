#pragma once
// One candidate per step: the lane operations of pair_kernel_lanes.hpp on plain doubles, so that
// the passes for CPUs without AVX2 (and GRAINSWEEP_SIMD=scalar), and the one-contact law
// (evaluate_contact, dem/contact/contact_model.hpp), are the same source as the vector passes,
// not a second statement of the contact law. Each operation is the IEEE operation the
// vector lane sets do per lane (keep and select give the same bits as their bitwise vector
// forms, abs and negate touch only the sign bit).

#include <cmath>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "dem/simd/pair_kernel_args.hpp"

namespace gs::dem {

struct ScalarLanes {
  static constexpr std::size_t width = 1;
  /// Candidates ahead whose j beads are prefetched, as in the vector passes.
  static constexpr std::size_t prefetch_ahead = 8;
  // The candidate lives in lane 0 of a two-lane vector (the compiler's generic vectors, on any
  // target): where the build may fuse a product and a sum into an FMA, the compiler then fuses
  // the same ones as in the four- and eight-lane passes, which a plain double does not (measured:
  // other bits in the rolling and damping terms). Lane 1 repeats lane 0 and is never read.
  using V = double __attribute__((vector_size(16)));
  using Mask = long long __attribute__((vector_size(16)));  // all ones or all zeros per lane

  static V zero() { return V{0.0, 0.0}; }
  static V set1(Real x) { return V{x, x}; }
  static V load(const Real* p) { return V{*p, *p}; }
  static V load_small(const std::int8_t* p) { return V{Real(*p), Real(*p)}; }
  using Code = std::size_t;  ///< a PairTable code
  static Code load_code(const std::uint8_t* p) { return *p; }
  static V lookup(const Real* table, Code code) { return set1(table[code]); }
  static void store(Real* p, V v) { *p = v[0]; }
  // A vector square root where the target has one: built lane by lane, the value would leave the
  // vector domain and the products using it could be fused differently.
  static V sqrt(V a) {
#if defined(__SSE2__)
    return V(_mm_sqrt_pd(__m128d(a)));
#else
    return V{std::sqrt(a[0]), std::sqrt(a[1])};
#endif
  }
  /// _mm_min_pd's rule: b unless a < b (so b where either is NaN).
  static V min(V a, V b) {
    return a < b ? a : b;
  }
  static V abs(V a) {
    using Bits = long long __attribute__((vector_size(16)));
    return V(Bits(a) & Bits{0x7fffffffffffffff, 0x7fffffffffffffff});
  }
  static V negate(V a) {
    return -a;
  }
  /// Not (a >= b), unordered true.
  static Mask not_greater_equal(V a, V b) {
    return ~(a >= b);
  }
  /// a > b, ordered.
  static Mask greater(V a, V b) {
    return a > b;
  }
  static Mask both(Mask a, Mask b) {
    return a & b;
  }
  /// The mask of a contact known to touch (one-contact callers).
  static Mask all() {
    return Mask{-1, -1};
  }
  static int bits(Mask m) {
    return m[0] != 0 ? 1 : 0;
  }
  /// m ? a : b per lane.
  static V select(Mask m, V a, V b) {
    return m ? a : b;
  }
  /// a where m, +0 elsewhere.
  static V keep(Mask m, V a) {
    return m ? a : zero();
  }

  /// Entries offset ... offset + 3 of the one row.
  static void load_rows(const Real* const* rows, int offset, V& c0, V& c1, V& c2, V& c3) {
    c0 = load(rows[0] + offset);
    c1 = load(rows[0] + offset + 1);
    c2 = load(rows[0] + offset + 2);
    c3 = load(rows[0] + offset + 3);
  }
  /// The first three entries of (row a - row b) from offset.
  static void load_row_difference(const Real* const* a, const Real* const* b, int offset, V& c0,
                                  V& c1, V& c2) {
    c0 = load(a[0] + offset) - load(b[0] + offset);
    c1 = load(a[0] + offset + 1) - load(b[0] + offset + 1);
    c2 = load(a[0] + offset + 2) - load(b[0] + offset + 2);
  }
  /// records[slot[0]] (records[0] if slot is null).
  static void store_sides(SideResult* records, const Index* slot, V fx, V fy, V fz, V tx, V ty,
                          V tz) {
    SideResult& r = records[slot ? std::size_t(slot[0]) : 0];
    r.force[0] = fx[0];
    r.force[1] = fy[0];
    r.force[2] = fz[0];
    r.torque[0] = tx[0];
    r.torque[1] = ty[0];
    r.torque[2] = tz[0];
  }
  /// ContactStatus: open 0, sticking 1, slipping 2.
  static void store_status(std::uint8_t* status, int touching, int slipping) {
    status[0] = std::uint8_t(touching + slipping);
  }
  static void prefetch(const void* p) {
    __builtin_prefetch(p);
  }
};

}  // namespace gs::dem
