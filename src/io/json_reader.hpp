#pragma once
// Strict reading of user JSON: every error names the JSON path, the value found and what was
// expected, and keys the reader never asked for are errors (finish()), so a typo cannot be
// silently ignored.

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace gs::io {

using Json = nlohmann::json;

class JsonReader {
 public:
  /// `path` is how the object is named in messages, e.g. "walls.top.motion".
  JsonReader(const Json& object, std::string path);
  /// The reader keeps a reference to the object: a temporary would be freed under it.
  JsonReader(Json&& object, std::string path) = delete;

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return object_.contains(key); }
  std::string child_path(const std::string& key) const;

  /// A number in [min, max]; `fallback` when absent. Integral JSON numbers are accepted.
  Real number(const std::string& key, Real fallback, Real min = -HUGE_VAL, Real max = HUGE_VAL);
  Real required_number(const std::string& key, Real min = -HUGE_VAL, Real max = HUGE_VAL);
  /// A number strictly above `exclusive_min` (a radius, a time step...).
  Real positive_number(const std::string& key, std::optional<Real> fallback,
                       Real exclusive_min = 0.0);
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max);
  std::int64_t required_integer(const std::string& key, std::int64_t min, std::int64_t max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  /// One of `allowed`; `fallback` when absent (empty fallback: required).
  std::string choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback = "");
  Vec3 vec3(const std::string& key, const Vec3& fallback);
  std::vector<Real> numbers(const std::string& key, std::size_t min_size);
  /// The sub-object at key (required unless `optional`); nullopt when optional and absent.
  std::optional<JsonReader> object(const std::string& key, bool optional = true);
  const Json& array(const std::string& key);  ///< required array
  const Json& raw(const std::string& key);    ///< marks the key used and returns it as is

  /// Throws for any key that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& found,
                         const std::string& expected) const;

 private:
  const Json& get(const std::string& key);
  const Json& object_;
  std::string path_;
  std::set<std::string> used_;
};

/// Short text of a JSON value for messages (long values are cut).
std::string describe(const Json& value);

}  // namespace gs::io
