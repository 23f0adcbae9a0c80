#pragma once
// Names of an enumeration's values from one table per enumeration, so that printing a value and
// reading it back cannot disagree.

#include <optional>
#include <string_view>
#include <utility>

namespace gs {

template <class E>
using EnumName = std::pair<E, const char*>;

/// The name of `value` in `table`, or "?" when the table lacks it.
template <class E, std::size_t N>
constexpr const char* enum_name(const EnumName<E> (&table)[N], E value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <class E, std::size_t N>
constexpr std::optional<E> enum_from_name(const EnumName<E> (&table)[N], std::string_view name) {
  for (const auto& [e, n] : table)
    if (name == n) return e;
  return std::nullopt;
}

}  // namespace gs
