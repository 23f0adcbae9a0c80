#include "pipeline/hash/canonical_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace gs::pipeline {

namespace {

void append(const nlohmann::json& v, const std::string& path, std::string& out) {
  using Type = nlohmann::json::value_t;
  switch (v.type()) {
    case Type::null:
      out += "null";
      return;
    case Type::boolean:
      out += v.get<bool>() ? "true" : "false";
      return;
    case Type::number_integer:
      out += std::to_string(v.get<std::int64_t>());
      return;
    case Type::number_unsigned:
      out += std::to_string(v.get<std::uint64_t>());
      return;
    case Type::number_float: {
      const double d = v.get<double>();
      if (!std::isfinite(d))
        throw InputError(msg(path.empty() ? "value" : path, ": found a non-finite number (", d,
                             "), which has no canonical JSON form"));
      out += canonical_double(d);
      return;
    }
    case Type::string:
      out += nlohmann::json(v.get<std::string>()).dump();
      return;
    case Type::array: {
      out += '[';
      for (std::size_t k = 0; k < v.size(); ++k) {
        if (k) out += ',';
        append(v[k], path + "[" + std::to_string(k) + "]", out);
      }
      out += ']';
      return;
    }
    case Type::object: {
      std::vector<std::string> keys;
      for (auto it = v.begin(); it != v.end(); ++it) keys.push_back(it.key());
      // Byte order, whatever the object's own ordering policy.
      std::sort(keys.begin(), keys.end(), [](const std::string& a, const std::string& b) {
        return std::lexicographical_compare(
            a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
              return static_cast<unsigned char>(x) < static_cast<unsigned char>(y);
            });
      });
      out += '{';
      for (std::size_t k = 0; k < keys.size(); ++k) {
        if (k) out += ',';
        out += nlohmann::json(keys[k]).dump();
        out += ':';
        append(v.at(keys[k]), path.empty() ? keys[k] : path + "." + keys[k], out);
      }
      out += '}';
      return;
    }
    case Type::binary:
    case Type::discarded:
      break;
  }
  throw InputError(msg(path.empty() ? "value" : path,
                       ": binary or discarded JSON values have no canonical form"));
}

}  // namespace

std::string canonical_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  GS_ASSERT(result.ec == std::errc(), "to_chars failed for a double");
  return std::string(buffer, result.ptr);
}

std::string canonical_dump(const nlohmann::json& value) {
  std::string out;
  append(value, "", out);
  return out;
}

}  // namespace gs::pipeline
