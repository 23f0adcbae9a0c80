#pragma once
// Relative tolerances with an absolute floor, for comparing a measured value with a reference.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace gs::validation {

/// |actual - expected| / |expected|; the absolute difference when expected is 0.
inline double relative_error(double actual, double expected) {
  const double diff = std::abs(actual - expected);
  return expected == 0 ? diff : diff / std::abs(expected);
}

/// Passes when |actual - expected| <= rel |expected| + floor. The message gives both values and
/// the relative error, so a failing log says by how much the check missed.
inline ::testing::AssertionResult near_relative(const std::string& what, double actual,
                                                double expected, double rel, double floor = 0) {
  const double diff = std::abs(actual - expected);
  if (diff <= rel * std::abs(expected) + floor) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << what << ": measured " << actual << ", expected " << expected << " (relative error "
         << relative_error(actual, expected) << ", tolerance " << rel << ", floor " << floor << ")";
}

}  // namespace gs::validation
