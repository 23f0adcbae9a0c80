#pragma once
// Canonical JSON text: the byte string that cache keys hash, so it must not depend on the order
// in which a program inserted keys, on locale, or on how a library chooses to print a double.
//
// Rules: no whitespace; object keys sorted by their UTF-8 bytes; strings escaped as JSON requires
// (nlohmann's escaping, which is fixed by RFC 8259 for the characters it must escape); integers
// in decimal; doubles as the shortest decimal string that parses back to the same double
// (std::to_chars without a precision, C++17 [charconv.to.chars]), so printing is exact and
// identical on every conforming implementation. nlohmann's own dump uses Grisu2, which
// round-trips but is not specified to be shortest, and prints 2.0 where to_chars prints 2; we do
// not rely on it. Non-finite doubles have no JSON form and are refused.

#include <nlohmann/json.hpp>

#include <string>

namespace gs::pipeline {

/// The canonical text of `value`; throws gs::InputError for NaN or infinite numbers, naming the
/// JSON path.
std::string canonical_dump(const nlohmann::json& value);

/// The canonical form of one double (exposed for tests).
std::string canonical_double(double value);

}  // namespace gs::pipeline
