#pragma once
// Input checks shared by the analysis functions. Every failure throws gs::InputError with a
// sentence naming the quantity, the offending value and what was expected, because these
// functions are called by the workflow engine on user data, where a NaN result would be cached
// silently.

#include <cstddef>
#include <span>
#include <string_view>

namespace gs::analysis::detail {

/// Throws unless every value of `values` is finite; names the first bad index.
void require_finite(std::span<const double> values, std::string_view what);

/// Throws unless `value` is finite.
void require_finite(double value, std::string_view what);

/// Throws unless `values.size() >= minimum`; `why` completes "at least N are needed ...".
void require_min_size(std::span<const double> values, std::size_t minimum, std::string_view what,
                      std::string_view why);

/// Throws unless both spans have the same length.
void require_same_size(std::span<const double> a, std::string_view what_a,
                       std::span<const double> b, std::string_view what_b);

/// Throws unless the values increase strictly (sorted, no duplicates).
void require_strictly_increasing(std::span<const double> values, std::string_view what);

/// Throws unless every value is > 0 (needed before taking logarithms or dividing).
void require_positive(std::span<const double> values, std::string_view what);

/// Throws unless `value > 0` and finite.
void require_positive(double value, std::string_view what);

}  // namespace gs::analysis::detail
