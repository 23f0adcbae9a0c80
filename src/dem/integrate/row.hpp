#pragma once
// Four doubles as one vector value (GCC/Clang vector extension: one AVX register on x86-64-v3,
// plain scalar code elsewhere): a row of a bead record, or a force or torque with a zero fourth
// entry. The bead pass works on these so that one operation covers x, y and z.

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__FMA__) || defined(__AVX__)
#include <immintrin.h>
#endif

#include "core/types.hpp"

// Without AVX (not the default build) GCC notes that a 32-byte vector is passed in memory
// rather than in a register; these functions are all inline, so no call crosses that ABI.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace gs::dem {

using Row = Real __attribute__((vector_size(4 * sizeof(Real))));
/// Four 64-bit masks (all ones: keep the entry of a Row, zero: clear it to +0).
using RowBits = std::int64_t __attribute__((vector_size(4 * sizeof(std::int64_t))));
/// A position rounded to float, fourth entry 0 (bookkeeping only, never physics).
using FloatRow = float __attribute__((vector_size(4 * sizeof(float))));

/// The row at p (32-byte aligned, as a bead record's rows are).
[[gnu::always_inline]] inline Row load_row(const Real* p) {
  Row r;
  std::memcpy(&r, __builtin_assume_aligned(p, 32), sizeof r);
  return r;
}

[[gnu::always_inline]] inline void store_row(Real* p, Row r) {
  std::memcpy(__builtin_assume_aligned(p, 32), &r, sizeof r);
}

/// a * b + c rounded once, whatever the compiler would contract: the integrator's kicks run in
/// two places (a run's first step, and fused into the bead pass), and they must give the same
/// bits in both, so that a run split in two equals one run.
[[gnu::always_inline]] inline Row fma_row(Row a, Row b, Row c) {
#ifdef __FMA__
  return Row(_mm256_fmadd_pd(__m256d(a), __m256d(b), __m256d(c)));
#else
  return Row{std::fma(a[0], b[0], c[0]), std::fma(a[1], b[1], c[1]), std::fma(a[2], b[2], c[2]),
             std::fma(a[3], b[3], c[3])};
#endif
}

[[gnu::always_inline]] inline Row broadcast(Real x) {
  return Row{x, x, x, x};
}

/// The first three entries, the fourth +0.
[[gnu::always_inline]] inline Row xyz(Row r) {
  return Row{r[0], r[1], r[2], 0.0};
}

/// r with the entries whose mask is zero set to +0.
[[gnu::always_inline]] inline Row keep(Row r, RowBits mask) {
  return Row(RowBits(r) & mask);
}

/// Whether every entry of r is finite: r - r is +0 exactly there (NaN from an infinity or NaN).
[[gnu::always_inline]] inline bool all_finite(Row r) {
  const RowBits finite = (r - r) == Row{};
#ifdef __AVX__
  return _mm256_movemask_pd(__m256d(finite)) == 0xF;
#else
  return finite[0] && finite[1] && finite[2] && finite[3];
#endif
}

[[gnu::always_inline]] inline Vec3 vec3(Row r) {
  return Vec3(r[0], r[1], r[2]);
}

[[gnu::always_inline]] inline Row row(const Vec3& v) {
  return Row{v.x(), v.y(), v.z(), 0.0};
}

}  // namespace gs::dem

#pragma GCC diagnostic pop
