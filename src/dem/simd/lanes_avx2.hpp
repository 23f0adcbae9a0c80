#pragma once
// Four candidates per step in AVX2 registers: the lane operations pair_kernel_lanes.hpp is
// written in. Arithmetic is the compiler's vector operators (+ - * /), the same IEEE operations
// in every lane set, so that a kernel's results do not depend on its width.

#ifdef __AVX2__

#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "dem/simd/pair_kernel_args.hpp"

// Never compiled out of line: an out-of-line copy would be shared by name with a translation
// unit compiled for another instruction set.
#define GS_LANES_INLINE [[gnu::always_inline]] inline

namespace gs::dem {

struct Avx2Lanes {
  static constexpr std::size_t width = 4;
  /// Candidates ahead of the current lane group whose j beads are prefetched (a multiple of
  /// width): the best of 16, 24 and 32 on the 4100-bead bench.
  static constexpr std::size_t prefetch_ahead = 24;
  using V = __v4df;     // __m256d without its may_alias attribute, which a template argument drops
  using Mask = __v4df;  // all ones or all zeros per lane

  GS_LANES_INLINE static V zero() { return _mm256_setzero_pd(); }
  /// The mask of lanes all known to touch (the wall pass).
  GS_LANES_INLINE static Mask all() { return Mask(_mm256_castsi256_pd(_mm256_set1_epi64x(-1))); }
  GS_LANES_INLINE static V set1(Real x) { return _mm256_set1_pd(x); }
  GS_LANES_INLINE static V load(const Real* p) { return _mm256_loadu_pd(p); }
  /// Four small integers as doubles.
  GS_LANES_INLINE static V load_small(const std::int8_t* p) {
    std::int32_t bytes;
    std::memcpy(&bytes, p, sizeof bytes);
    return _mm256_cvtepi32_pd(_mm_cvtepi8_epi32(_mm_cvtsi32_si128(bytes)));
  }
  /// Four PairTable codes as 32-bit indices.
  using Code = __m128i;
  GS_LANES_INLINE static Code load_code(const std::uint8_t* p) {
    std::int32_t bytes;
    std::memcpy(&bytes, p, sizeof bytes);
    return _mm_cvtepu8_epi32(_mm_cvtsi32_si128(bytes));
  }
  /// table[code] per lane (a gather from the table, which stays in the first-level cache).
  GS_LANES_INLINE static V lookup(const Real* table, Code code) {
    // The masked form, whose source operand is given: GCC 12's plain form starts from an
    // undefined value and warns wherever it is inlined.
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), table, code, all, sizeof(Real));
  }
  GS_LANES_INLINE static void store(Real* p, V v) { _mm256_storeu_pd(p, v); }
  GS_LANES_INLINE static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  GS_LANES_INLINE static V min(V a, V b) { return _mm256_min_pd(a, b); }
  GS_LANES_INLINE static V abs(V a) {
    return _mm256_and_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff)));
  }
  GS_LANES_INLINE static V negate(V a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
  /// Not (a >= b), unordered true.
  GS_LANES_INLINE static Mask not_greater_equal(V a, V b) {
    return _mm256_cmp_pd(a, b, _CMP_NGE_UQ);
  }
  /// a > b, ordered.
  GS_LANES_INLINE static Mask greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  GS_LANES_INLINE static Mask both(Mask a, Mask b) { return _mm256_and_pd(a, b); }
  GS_LANES_INLINE static int bits(Mask m) { return _mm256_movemask_pd(m); }
  /// m ? a : b per lane.
  GS_LANES_INLINE static V select(Mask m, V a, V b) { return _mm256_blendv_pd(b, a, m); }
  /// a where m, +0 elsewhere.
  GS_LANES_INLINE static V keep(Mask m, V a) { return _mm256_and_pd(m, a); }

  GS_LANES_INLINE static void transpose(V r0, V r1, V r2, V r3, V& c0, V& c1, V& c2, V& c3) {
    const V t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);
    const V t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);
    c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
    c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
    c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
    c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
  }
  /// Columns c0..c3 of the four aligned 4-double rows at rows[lane] + offset.
  GS_LANES_INLINE static void load_rows(const Real* const* rows, int offset, V& c0, V& c1, V& c2,
                                        V& c3) {
    transpose(_mm256_load_pd(rows[0] + offset), _mm256_load_pd(rows[1] + offset),
              _mm256_load_pd(rows[2] + offset), _mm256_load_pd(rows[3] + offset), c0, c1, c2, c3);
  }
  /// The first three columns of (row a - row b): subtracting per lane before the transpose is
  /// the same subtractions with one transpose fewer.
  GS_LANES_INLINE static void load_row_difference(const Real* const* a, const Real* const* b,
                                                  int offset, V& c0, V& c1, V& c2) {
    V unused;
    transpose(_mm256_load_pd(a[0] + offset) - _mm256_load_pd(b[0] + offset),
              _mm256_load_pd(a[1] + offset) - _mm256_load_pd(b[1] + offset),
              _mm256_load_pd(a[2] + offset) - _mm256_load_pd(b[2] + offset),
              _mm256_load_pd(a[3] + offset) - _mm256_load_pd(b[3] + offset), c0, c1, c2, unused);
  }
  /// records[slot[lane]] (records[lane] if slot is null) from the lanes of (force, torque): two
  /// transposes, so that each record is two aligned 32-byte stores into its own cache line.
  GS_LANES_INLINE static void store_sides(SideResult* records, const Index* slot, V fx, V fy, V fz,
                                          V tx, V ty, V tz) {
    const V z = zero();
    V first[4], second[4];
    transpose(fx, fy, fz, tx, first[0], first[1], first[2], first[3]);
    transpose(ty, tz, z, z, second[0], second[1], second[2], second[3]);
    for (std::size_t lane = 0; lane < width; ++lane) {
      // The record as six doubles: force[0..2], torque[0] | torque[1..2].
      Real* record = reinterpret_cast<Real*>(records + (slot ? std::size_t(slot[lane]) : lane));
      _mm256_storeu_pd(record, first[lane]);
      _mm_storeu_pd(record + 4, _mm256_castpd256_pd128(second[lane]));
    }
  }
  /// ContactStatus per lane: open 0, sticking 1, slipping 2 (slipping lanes are touching ones).
  GS_LANES_INLINE static void store_status(std::uint8_t* status, int touching, int slipping) {
    for (std::size_t lane = 0; lane < width; ++lane)
      status[lane] = std::uint8_t(((touching >> lane) & 1) + ((slipping >> lane) & 1));
  }
  GS_LANES_INLINE static void prefetch(const void* p) {
    _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
  }
};

}  // namespace gs::dem

#endif  // __AVX2__
