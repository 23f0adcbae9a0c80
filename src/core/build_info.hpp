#pragma once
// What this program was built from and how: recorded in every cache manifest and exported
// summary (pipeline/provenance.hpp) and printed by `grainsweep --version`, so that a result
// names the code that computed it.

namespace gs {

struct BuildInfo {
  const char* version;     ///< the CMake project version
  const char* git_commit;  ///< full SHA-1 at build time, or "unknown" outside a git checkout
  bool git_dirty;          ///< tracked files differed from that commit
  const char* build_type;  ///< CMAKE_BUILD_TYPE ("Release", ...)
  const char* arch_flags;  ///< the target flags every file is compiled with ("-march=...")
};

const BuildInfo& build_info();

}  // namespace gs
