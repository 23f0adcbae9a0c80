#include "io/json_reader.hpp"

#include <cmath>

namespace gs::io {

std::string describe(const Json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text + " (" + value.type_name() + ")";
}

JsonReader::JsonReader(const Json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  if (!object_.is_object())
    throw InputError(msg(path_.empty() ? "document" : path_, ": found ", describe(object_),
                         ", expected an object"));
}

std::string JsonReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& found,
                      const std::string& expected) const {
  throw InputError(msg(child_path(key), ": found ", found, ", expected ", expected));
}

const Json& JsonReader::get(const std::string& key) {
  used_.insert(key);
  return object_.at(key);
}

const Json& JsonReader::raw(const std::string& key) {
  if (!has(key)) fail(key, "nothing", "a value (the field is required)");
  return get(key);
}

Real JsonReader::number(const std::string& key, Real fallback, Real min, Real max) {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_number()) fail(key, describe(v), "a number");
  const Real x = v.get<Real>();
  if (!std::isfinite(x) || x < min || x > max)
    fail(key, describe(v), msg("a number in [", min, ", ", max, "]"));
  return x;
}

Real JsonReader::required_number(const std::string& key, Real min, Real max) {
  if (!has(key)) fail(key, "nothing", msg("a number in [", min, ", ", max, "] (required)"));
  return number(key, 0, min, max);
}

Real JsonReader::positive_number(const std::string& key, std::optional<Real> fallback,
                                 Real exclusive_min) {
  if (!has(key)) {
    if (!fallback) fail(key, "nothing", msg("a number above ", exclusive_min, " (required)"));
    return *fallback;
  }
  const Json& v = get(key);
  if (!v.is_number() || !(v.get<Real>() > exclusive_min) || !std::isfinite(v.get<Real>()))
    fail(key, describe(v), msg("a finite number above ", exclusive_min));
  return v.get<Real>();
}

std::int64_t JsonReader::integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                                 std::int64_t max) {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  bool integral = v.is_number_integer();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    integral = std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15;
  }
  if (!integral) fail(key, describe(v), msg("an integer in [", min, ", ", max, "]"));
  const auto x =
      v.is_number_float() ? static_cast<std::int64_t>(v.get<double>()) : v.get<std::int64_t>();
  if (x < min || x > max) fail(key, describe(v), msg("an integer in [", min, ", ", max, "]"));
  return x;
}

std::int64_t JsonReader::required_integer(const std::string& key, std::int64_t min,
                                          std::int64_t max) {
  if (!has(key)) fail(key, "nothing", msg("an integer in [", min, ", ", max, "] (required)"));
  return integer(key, 0, min, max);
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_boolean()) fail(key, describe(v), "true or false");
  return v.get<bool>();
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_string()) fail(key, describe(v), "a string");
  return v.get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) {
  std::string names;
  for (const auto& a : allowed) names += (names.empty() ? "\"" : ", \"") + a + "\"";
  if (!has(key)) {
    if (fallback.empty()) fail(key, "nothing", "one of " + names + " (required)");
    return fallback;
  }
  const Json& v = get(key);
  if (v.is_string())
    for (const auto& a : allowed)
      if (v.get<std::string>() == a) return a;
  fail(key, describe(v), "one of " + names);
}

Vec3 JsonReader::vec3(const std::string& key, const Vec3& fallback) {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_array() || v.size() != 3) fail(key, describe(v), "an array of 3 numbers");
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    if (!v[c].is_number() || !std::isfinite(v[c].get<Real>()))
      fail(key, describe(v), "an array of 3 finite numbers");
    out[c] = v[c].get<Real>();
  }
  return out;
}

std::vector<Real> JsonReader::numbers(const std::string& key, std::size_t min_size) {
  const Json& v = raw(key);
  if (!v.is_array() || v.size() < min_size)
    fail(key, describe(v), msg("an array of at least ", min_size, " numbers"));
  std::vector<Real> out;
  for (const Json& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<Real>()))
      fail(key, describe(v), "an array of finite numbers");
    out.push_back(x.get<Real>());
  }
  return out;
}

std::optional<JsonReader> JsonReader::object(const std::string& key, bool optional) {
  if (!has(key)) {
    if (optional) return std::nullopt;
    fail(key, "nothing", "an object (required)");
  }
  const Json& v = get(key);
  if (!v.is_object()) fail(key, describe(v), "an object");
  return JsonReader(v, child_path(key));
}

const Json& JsonReader::array(const std::string& key) {
  const Json& v = raw(key);
  if (!v.is_array()) fail(key, describe(v), "an array");
  return v;
}

void JsonReader::finish() const {
  for (const auto& [key, value] : object_.items())
    if (!used_.count(key))
      throw InputError(msg(child_path(key), ": unknown field (value ", describe(value),
                           "); check the spelling against the documented format"));
}

}  // namespace gs::io
