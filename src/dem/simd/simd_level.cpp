#include "dem/simd/simd_level.hpp"

#include <cstdlib>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "dem/simd/pair_kernel_avx512.hpp"

namespace gs::dem {

const char* isa_name(PairKernelIsa isa) {
  static constexpr EnumName<PairKernelIsa> kNames[] = {{PairKernelIsa::avx512, "avx512"},
                                                       {PairKernelIsa::avx2, "avx2"},
                                                       {PairKernelIsa::scalar, "scalar"}};
  return enum_name(kNames, isa);
}

bool isa_available(PairKernelIsa isa) {
  switch (isa) {
    case PairKernelIsa::scalar:
      return true;
    case PairKernelIsa::avx2:
#ifdef __AVX2__
      return true;
#else
      return false;
#endif
    case PairKernelIsa::avx512:
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
      return avx512_pair_kernel_built() && __builtin_cpu_supports("avx512f") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512bw");
#else
      return false;
#endif
  }
  return false;
}

PairKernelIsa best_pair_kernel_isa() {
  for (PairKernelIsa isa : {PairKernelIsa::avx512, PairKernelIsa::avx2})
    if (isa_available(isa)) return isa;
  return PairKernelIsa::scalar;
}

PairKernelIsa parse_pair_kernel_isa(const std::string& name, const char* source) {
  if (name == "auto") return best_pair_kernel_isa();
  for (PairKernelIsa isa : {PairKernelIsa::avx512, PairKernelIsa::avx2, PairKernelIsa::scalar}) {
    if (name != isa_name(isa)) continue;
    if (!isa_available(isa))
      throw InputError(msg(source, " = \"", name, "\": this build or CPU has no ", name,
                           " pair kernel; the widest here is \"", isa_name(best_pair_kernel_isa()),
                           "\""));
    return isa;
  }
  throw InputError(
      msg(source, " = \"", name, "\": expected one of \"auto\", \"avx512\", \"avx2\", \"scalar\""));
}

PairKernelIsa default_pair_kernel_isa() {
  const char* env = std::getenv("GRAINSWEEP_SIMD");
  if (env == nullptr || *env == '\0') return best_pair_kernel_isa();
  return parse_pair_kernel_isa(env, "GRAINSWEEP_SIMD");
}

}  // namespace gs::dem
