#pragma once
// The AVX-512 wall pass (wall_kernel_lanes.hpp eight lanes wide), compiled in its own
// translation unit with AVX-512 enabled, like the pair pass (pair_kernel_avx512.hpp). Call it
// only where avx512_pair_kernel_built() and the CPU has AVX-512.

#include "dem/simd/wall_batch.hpp"

namespace gs::dem {

/// Defined for the eight ContactModel specialisations of ModelVariant.
template <class Model>
void wall_range_avx512(const WallLawArgs& a, WallBatch& b);

}  // namespace gs::dem
