#include "pipeline/provenance.hpp"

#include <string>

#include "core/build_info.hpp"
#include "dem/simd/simd_level.hpp"

namespace gs::pipeline {

nlohmann::json provenance() {
  const BuildInfo& b = build_info();
  const std::string arch = b.arch_flags;
  return {{"program", "grainsweep"},
          {"version", b.version},
          {"git_commit", b.git_commit},
          {"git_dirty", b.git_dirty},
          {"build_type", b.build_type},
          {"arch_flags", arch.empty() ? "compiler default" : arch},
          {"instruction_set", dem::isa_name(dem::default_pair_kernel_isa())}};
}

}  // namespace gs::pipeline
