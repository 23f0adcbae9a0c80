#pragma once
// The AVX-512 pair pass (pair_kernel_lanes.hpp eight lanes wide), compiled in its own
// translation unit with AVX-512 enabled. Call it only where avx512_pair_kernel_built() and the
// CPU has AVX-512 (simd_level.hpp decides); it gives the same bits as pair_range_avx2.

#include <cstddef>

#include "dem/simd/pair_kernel_args.hpp"

namespace gs::dem {

/// Whether this build contains the AVX-512 kernel (x86-64 builds with GCC or Clang).
bool avx512_pair_kernel_built();

/// Candidates [begin, end), eight at a time (multiples of CandidateLanes::kLanes). Defined for
/// the eight ContactModel specialisations of ModelVariant, each with the constants per candidate
/// and Coded (PairKernelArgs::pair_code).
template <class Model, bool Coded = false>
bool pair_range_avx512(const PairKernelArgs& a, std::size_t begin, std::size_t end);

}  // namespace gs::dem
