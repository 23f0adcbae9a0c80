#pragma once
// Which pair kernel a stepper runs. Every kernel gives the same bits for a candidate (the AVX
// ones do the same IEEE operations per lane; tests/unit/dem/test_pair_kernel.cpp compares them),
// so the choice changes speed only, and a cached or resumed result is the same on any CPU.
// The default is the widest the CPU and the build allow; the environment variable
// GRAINSWEEP_SIMD (auto, avx512, avx2, scalar) overrides it, for comparisons.

#include <string>

namespace gs::dem {

enum class PairKernelIsa { scalar, avx2, avx512 };

const char* isa_name(PairKernelIsa isa);

/// Whether this build has the kernel and this CPU can run it.
bool isa_available(PairKernelIsa isa);

/// The widest available kernel.
PairKernelIsa best_pair_kernel_isa();

/// The kernel named by `name` (auto, avx512, avx2, scalar); throws InputError naming the
/// accepted values if it is unknown, or if that kernel is not available here.
PairKernelIsa parse_pair_kernel_isa(const std::string& name, const char* source);

/// GRAINSWEEP_SIMD if set, else the widest available kernel.
PairKernelIsa default_pair_kernel_isa();

}  // namespace gs::dem
