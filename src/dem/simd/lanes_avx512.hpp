#pragma once
// Eight candidates per step in AVX-512 registers: the lane set of lanes_avx2.hpp twice as wide.
// Included only by pair_kernel_avx512.cpp, the one translation unit compiled with AVX-512
// enabled; the stepper calls it only where the CPU has AVX-512 (simd_level.hpp).

#if defined(__AVX512F__) && defined(__AVX512DQ__) && defined(__AVX512VL__) && defined(__AVX512BW__)

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "dem/simd/pair_kernel_args.hpp"

namespace gs::dem {

struct Avx512Lanes {
  static constexpr std::size_t width = 8;
  /// Candidates ahead whose j beads are prefetched (a multiple of width).
  static constexpr std::size_t prefetch_ahead = 32;
  using V = __v8df;  // __m512d without its may_alias attribute, which a template argument drops
  using Mask = __mmask8;

  [[gnu::always_inline]] static V zero() { return _mm512_setzero_pd(); }
  /// The mask of lanes all known to touch (the wall pass).
  [[gnu::always_inline]] static Mask all() { return Mask(0xff); }
  [[gnu::always_inline]] static V set1(Real x) { return _mm512_set1_pd(x); }
  [[gnu::always_inline]] static V load(const Real* p) { return _mm512_loadu_pd(p); }
  /// Eight small integers as doubles.
  [[gnu::always_inline]] static V load_small(const std::int8_t* p) {
    return _mm512_cvtepi32_pd(
        _mm256_cvtepi8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p))));
  }
  /// Eight PairTable codes, as the indices of a permutation.
  using Code = __m512i;
  [[gnu::always_inline]] static Code load_code(const std::uint8_t* p) {
    return _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
  }
  /// table[code] per lane: the eight-entry table is one register.
  [[gnu::always_inline]] static V lookup(const Real* table, Code code) {
    return _mm512_permutexvar_pd(code, _mm512_load_pd(table));
  }
  [[gnu::always_inline]] static void store(Real* p, V v) { _mm512_storeu_pd(p, v); }
  [[gnu::always_inline]] static V sqrt(V a) { return _mm512_sqrt_pd(a); }
  [[gnu::always_inline]] static V min(V a, V b) { return _mm512_min_pd(a, b); }
  [[gnu::always_inline]] static V abs(V a) {
    return _mm512_and_pd(a, _mm512_castsi512_pd(_mm512_set1_epi64(0x7fffffffffffffff)));
  }
  [[gnu::always_inline]] static V negate(V a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
  [[gnu::always_inline]] static Mask not_greater_equal(V a, V b) {
    return _mm512_cmp_pd_mask(a, b, _CMP_NGE_UQ);
  }
  [[gnu::always_inline]] static Mask greater(V a, V b) {
    return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ);
  }
  [[gnu::always_inline]] static Mask both(Mask a, Mask b) { return Mask(a & b); }
  [[gnu::always_inline]] static int bits(Mask m) { return int(m); }
  [[gnu::always_inline]] static V select(Mask m, V a, V b) { return _mm512_mask_blend_pd(m, b, a); }
  [[gnu::always_inline]] static V keep(Mask m, V a) { return _mm512_maskz_mov_pd(m, a); }

  /// Lanes k and k + 4 of a row pair side by side: [rows[k] + offset | rows[k + 4] + offset].
  [[gnu::always_inline]] static V row_pair(const Real* const* rows, int k, int offset) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(rows[k] + offset)),
                              _mm256_load_pd(rows[k + 4] + offset), 1);
  }
  /// Row pairs z0..z3 (z_k = [row k | row k+4], 4 doubles each) to columns c0..c3 (8 lanes).
  [[gnu::always_inline]] static void transpose(V z0, V z1, V z2, V z3, V& c0, V& c1, V& c2, V& c3) {
    // Per 128-bit chunk: t0 = (r0.0 r1.0 | r0.2 r1.2 | r4.0 r5.0 | r4.2 r5.2), and so on.
    const V t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
    const V t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
    const __m512i even = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i odd = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    c0 = _mm512_permutex2var_pd(t0, even, t2);
    c1 = _mm512_permutex2var_pd(t1, even, t3);
    c2 = _mm512_permutex2var_pd(t0, odd, t2);
    c3 = _mm512_permutex2var_pd(t1, odd, t3);
  }
  [[gnu::always_inline]] static void load_rows(const Real* const* rows, int offset, V& c0, V& c1,
                                               V& c2, V& c3) {
    transpose(row_pair(rows, 0, offset), row_pair(rows, 1, offset), row_pair(rows, 2, offset),
              row_pair(rows, 3, offset), c0, c1, c2, c3);
  }
  [[gnu::always_inline]] static void load_row_difference(const Real* const* a, const Real* const* b,
                                                         int offset, V& c0, V& c1, V& c2) {
    V unused;
    transpose(row_pair(a, 0, offset) - row_pair(b, 0, offset),
              row_pair(a, 1, offset) - row_pair(b, 1, offset),
              row_pair(a, 2, offset) - row_pair(b, 2, offset),
              row_pair(a, 3, offset) - row_pair(b, 3, offset), c0, c1, c2, unused);
  }
  /// records[slot[lane]] (records[lane] if slot is null): force[0..2], torque[0] as one 32-byte
  /// store, torque[1..2] as one 16-byte store.
  [[gnu::always_inline]] static void store_sides(SideResult* records, const Index* slot, V fx, V fy,
                                                 V fz, V tx, V ty, V tz) {
    // t0 = (fx0 fy0 | fx2 fy2 | fx4 fy4 | fx6 fy6), t1 the odd lanes; t2, t3 for (fz, tx).
    const V t0 = _mm512_unpacklo_pd(fx, fy), t1 = _mm512_unpackhi_pd(fx, fy);
    const V t2 = _mm512_unpacklo_pd(fz, tx), t3 = _mm512_unpackhi_pd(fz, tx);
    const __m512i low = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
    const __m512i high = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
    // Lanes (0 | 2), (4 | 6), (1 | 3), (5 | 7), one lane per 256-bit half.
    const V halves[4] = {_mm512_permutex2var_pd(t0, low, t2), _mm512_permutex2var_pd(t0, high, t2),
                         _mm512_permutex2var_pd(t1, low, t3), _mm512_permutex2var_pd(t1, high, t3)};
    constexpr int lane_of[4][2] = {{0, 2}, {4, 6}, {1, 3}, {5, 7}};
    Real* record[8];
    for (std::size_t lane = 0; lane < width; ++lane)
      record[lane] = reinterpret_cast<Real*>(records + (slot ? std::size_t(slot[lane]) : lane));
    for (int h = 0; h < 4; ++h) {
      _mm256_storeu_pd(record[lane_of[h][0]], _mm512_castpd512_pd256(halves[h]));
      _mm256_storeu_pd(record[lane_of[h][1]], _mm512_extractf64x4_pd(halves[h], 1));
    }
    // s0's 128-bit chunk c is lane 2c's (ty, tz), s1's lane 2c + 1's.
    const V s0 = _mm512_unpacklo_pd(ty, tz), s1 = _mm512_unpackhi_pd(ty, tz);
    _mm_storeu_pd(record[0] + 4, _mm512_castpd512_pd128(s0));
    _mm_storeu_pd(record[2] + 4, _mm512_extractf64x2_pd(s0, 1));
    _mm_storeu_pd(record[4] + 4, _mm512_extractf64x2_pd(s0, 2));
    _mm_storeu_pd(record[6] + 4, _mm512_extractf64x2_pd(s0, 3));
    _mm_storeu_pd(record[1] + 4, _mm512_castpd512_pd128(s1));
    _mm_storeu_pd(record[3] + 4, _mm512_extractf64x2_pd(s1, 1));
    _mm_storeu_pd(record[5] + 4, _mm512_extractf64x2_pd(s1, 2));
    _mm_storeu_pd(record[7] + 4, _mm512_extractf64x2_pd(s1, 3));
  }
  /// ContactStatus per lane as eight bytes: touching adds 1, slipping another 1.
  [[gnu::always_inline]] static void store_status(std::uint8_t* status, int touching,
                                                  int slipping) {
    const __m128i one = _mm_set1_epi8(1);
    const __m128i s = _mm_add_epi8(_mm_maskz_mov_epi8(__mmask16(touching), one),
                                   _mm_maskz_mov_epi8(__mmask16(slipping), one));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(status), s);
  }
  [[gnu::always_inline]] static void prefetch(const void* p) {
    _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
  }
};

}  // namespace gs::dem

#endif
