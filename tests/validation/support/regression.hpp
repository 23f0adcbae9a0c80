#pragma once
// Regression values: numbers the code produced once, recorded in data/validation/<name>.json,
// against which later runs are compared with a tight relative tolerance. They guard against
// unintended changes; correctness is the business of the closed-form checks next to them.
//
// Recording: run a validation binary directly (not through ctest, whose parallel runs would
// race on the file) with GS_RECORD_REGRESSION=1 in the environment; every checked value is then
// written to its file instead of compared, together with the command in the file's "command".

#include <gtest/gtest.h>

#include <string>

namespace gs::validation {

/// Compares `value` with the entry `key` of data/validation/<file>.json (relative tolerance
/// `rel`), or records it when GS_RECORD_REGRESSION is set. A missing entry fails.
::testing::AssertionResult matches_recorded(const std::string& file, const std::string& key,
                                            double value, double rel);

}  // namespace gs::validation
