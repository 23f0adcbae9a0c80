#include "cli/version.hpp"

#include "core/build_info.hpp"
#include "core/error.hpp"
#include "dem/simd/simd_level.hpp"

namespace gs::cli {

std::string version_text() {
  const BuildInfo& b = build_info();
  const std::string arch = b.arch_flags;
  return msg("grainsweep ", b.version, "\ncommit ", b.git_commit,
             b.git_dirty ? " (tracked files modified)" : "", "\nbuild ", b.build_type, ", ",
             arch.empty() ? "compiler default target" : arch, "\npair kernel ",
             dem::isa_name(dem::default_pair_kernel_isa()), " (GRAINSWEEP_SIMD chooses)");
}

}  // namespace gs::cli
