#pragma once
// Which program computed a result: recorded in every cache entry's manifest and in the exported
// summary. The pair kernel's instruction set is named because it is chosen at run time
// (GRAINSWEEP_SIMD, or the CPU): a result should say which kernel produced it.

#include <nlohmann/json.hpp>

namespace gs::pipeline {

/// {"program", "version", "git_commit", "git_dirty", "build_type", "arch_flags",
///  "instruction_set"}: the build (core/build_info.hpp) and the pair kernel this process uses.
nlohmann::json provenance();

}  // namespace gs::pipeline
