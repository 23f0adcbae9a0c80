#include "analysis/checks.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"

namespace gs::analysis::detail {

void require_finite(std::span<const double> values, std::string_view what) {
  // Branch-free scan first (an exponent of all ones marks NaN and ±inf), so that the common
  // all-finite case vectorises; only a failure pays for locating the bad sample.
  constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
  bool bad = false;
  for (double v : values) bad |= (std::bit_cast<std::uint64_t>(v) & kExponent) == kExponent;
  if (!bad) return;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(msg(what, "[", i, "] is ", values[i],
                           "; every sample must be a finite number (remove or repair NaN and "
                           "infinite samples before analysis)."));
    }
  }
}

void require_finite(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    throw InputError(msg(what, " is ", value, "; a finite number was expected."));
  }
}

void require_min_size(std::span<const double> values, std::size_t minimum, std::string_view what,
                      std::string_view why) {
  if (values.size() < minimum) {
    throw InputError(msg(what, " has ", values.size(), " samples; at least ", minimum,
                         " are needed ", why, "."));
  }
}

void require_same_size(std::span<const double> a, std::string_view what_a,
                       std::span<const double> b, std::string_view what_b) {
  if (a.size() != b.size()) {
    throw InputError(msg(what_a, " has ", a.size(), " values but ", what_b, " has ", b.size(),
                         "; they must have the same length."));
  }
}

void require_strictly_increasing(std::span<const double> values, std::string_view what) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) {
      throw InputError(msg(what, "[", i, "] = ", values[i], " does not exceed ", what, "[", i - 1,
                           "] = ", values[i - 1], "; the values must increase strictly."));
    }
  }
}

void require_positive(std::span<const double> values, std::string_view what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0)) {
      throw InputError(msg(what, "[", i, "] is ", values[i], "; a positive value was expected."));
    }
  }
}

void require_positive(double value, std::string_view what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(msg(what, " is ", value, "; a positive finite value was expected."));
  }
}

}  // namespace gs::analysis::detail
