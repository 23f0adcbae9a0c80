#pragma once
// The wall pass (wall_kernel_lanes.hpp) of each instruction set, chosen as the pair pass is
// (pair_kernel.hpp): one contact per step (lanes_scalar.hpp), four (AVX2) or eight (AVX-512,
// wall_kernel_avx512.hpp). All give the bits of evaluate_contact on each contact.

#include "dem/simd/lanes_avx2.hpp"
#include "dem/simd/lanes_scalar.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/simd/wall_batch.hpp"
#include "dem/simd/wall_kernel_avx512.hpp"
#include "dem/simd/wall_kernel_lanes.hpp"

namespace gs::dem {

/// A wall pass over b's contacts, padded to a whole lane group (WallBatch::pad).
using WallPass = void (*)(const WallLawArgs&, WallBatch&);

template <class Model>
void wall_range_scalar(const WallLawArgs& a, WallBatch& b) {
  wall_lanes<ScalarLanes, Model>(a, b);
}

#ifdef __AVX2__
template <class Model>
void wall_range_avx2(const WallLawArgs& a, WallBatch& b) {
  wall_lanes<Avx2Lanes, Model>(a, b);
}
#endif

/// The wall pass of `isa` for Model (chosen once per force evaluation).
template <class Model>
WallPass wall_pass_for(PairKernelIsa isa) {
  switch (isa) {
    case PairKernelIsa::avx512:
      return &wall_range_avx512<Model>;
    case PairKernelIsa::avx2:
#ifdef __AVX2__
      return &wall_range_avx2<Model>;
#else
      [[fallthrough]];
#endif
    case PairKernelIsa::scalar:
      break;
  }
  return &wall_range_scalar<Model>;
}

}  // namespace gs::dem
