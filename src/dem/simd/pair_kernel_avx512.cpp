// Compiled with AVX-512 enabled (src/dem/CMakeLists.txt): only plain data crosses into this unit
// (pair_kernel_args.hpp), and it instantiates nothing that other units also instantiate.

#include "dem/simd/pair_kernel_avx512.hpp"

#include "dem/contact/model_traits.hpp"

#if defined(GS_BUILD_AVX512_KERNEL)
// GCC 12 warns inside its own AVX-512 intrinsics, whose _mm512_undefined_pd() is written
// `__m512d __Y = __Y;` (a deliberate undefined value), wherever they are inlined.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "dem/simd/lanes_avx512.hpp"
#include "dem/simd/pair_kernel_lanes.hpp"
#endif

namespace gs::dem {

#if defined(GS_BUILD_AVX512_KERNEL)

bool avx512_pair_kernel_built() {
  return true;
}

template <class Model, bool Coded>
bool pair_range_avx512(const PairKernelArgs& a, std::size_t begin, std::size_t end) {
  return pair_lanes<Avx512Lanes, Model, Coded>(a, begin, end);
}

#else

bool avx512_pair_kernel_built() {
  return false;
}

// Never called (the stepper asks avx512_pair_kernel_built() first); defined so that the
// dispatch links in every build.
template <class Model, bool Coded>
bool pair_range_avx512(const PairKernelArgs&, std::size_t, std::size_t) {
  return false;
}

#endif

// The sixteen passes of ModelVariant x {per-candidate constants, Coded}.
#define GS_AVX512_PASSES(friction, damping, rolling)                                \
  template bool pair_range_avx512<ContactModel<friction, damping, rolling>, false>( \
      const PairKernelArgs&, std::size_t, std::size_t);                             \
  template bool pair_range_avx512<ContactModel<friction, damping, rolling>, true>(  \
      const PairKernelArgs&, std::size_t, std::size_t);
GS_AVX512_PASSES(true, true, true)
GS_AVX512_PASSES(true, true, false)
GS_AVX512_PASSES(true, false, true)
GS_AVX512_PASSES(true, false, false)
GS_AVX512_PASSES(false, true, true)
GS_AVX512_PASSES(false, true, false)
GS_AVX512_PASSES(false, false, true)
GS_AVX512_PASSES(false, false, false)
#undef GS_AVX512_PASSES

}  // namespace gs::dem
