#pragma once
// Errors carry a full sentence for the user: what was found, where, and what was expected.

#include <sstream>
#include <stdexcept>
#include <string>

namespace gs {

/// Invalid user input (JSON field, CLI argument, file contents).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The simulation left its domain of validity (NaN, runaway overlap, particle through a wall).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds a message from streamable parts: gs::msg("step ", n, ": overlap ", d).
template <class... Parts>
std::string msg(const Parts&... parts) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << parts);
  return out.str();
}

}  // namespace gs

/// Programming-error check that stays on in Release: a violated invariant is a bug, not input.
#define GS_ASSERT(cond, ...)                                                               \
  do {                                                                                     \
    if (!(cond))                                                                           \
      throw std::logic_error(::gs::msg(__FILE__, ":", __LINE__, ": ", #cond, " ", ##__VA_ARGS__)); \
  } while (0)
