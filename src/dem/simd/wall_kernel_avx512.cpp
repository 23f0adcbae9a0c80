// Compiled with AVX-512 enabled (src/dem/CMakeLists.txt): only plain data crosses into this unit
// (wall_batch.hpp), and it instantiates nothing that other units also instantiate.

#include "dem/simd/wall_kernel_avx512.hpp"

#include "dem/contact/model_traits.hpp"

#if defined(GS_BUILD_AVX512_KERNEL)
// As in pair_kernel_avx512.cpp: GCC 12 warns inside its own AVX-512 intrinsics.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "dem/simd/lanes_avx512.hpp"
#include "dem/simd/wall_kernel_lanes.hpp"
#endif

namespace gs::dem {

#if defined(GS_BUILD_AVX512_KERNEL)
template <class Model>
void wall_range_avx512(const WallLawArgs& a, WallBatch& b) {
  wall_lanes<Avx512Lanes, Model>(a, b);
}
#else
// Never called (the stepper asks avx512_pair_kernel_built() first); defined so that the
// dispatch links in every build.
template <class Model>
void wall_range_avx512(const WallLawArgs&, WallBatch&) {}
#endif

template void wall_range_avx512<ContactModel<true, true, true>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<true, true, false>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<true, false, true>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<true, false, false>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<false, true, true>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<false, true, false>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<false, false, true>>(const WallLawArgs&, WallBatch&);
template void wall_range_avx512<ContactModel<false, false, false>>(const WallLawArgs&, WallBatch&);

}  // namespace gs::dem
