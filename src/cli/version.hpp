#pragma once

#include <string>

namespace gs::cli {

/// What `grainsweep --version` prints: version, git commit, build type and target flags, and the
/// pair kernel this CPU runs (core/build_info.hpp).
std::string version_text();

}  // namespace gs::cli
