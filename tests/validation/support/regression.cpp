#include "regression.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>

namespace gs::validation {

namespace {

std::string path_of(const std::string& file) {
  return std::string(GS_SOURCE_DIR) + "/data/validation/" + file + ".json";
}

nlohmann::json load(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

}  // namespace

::testing::AssertionResult matches_recorded(const std::string& file, const std::string& key,
                                            double value, double rel) {
  const std::string path = path_of(file);
  nlohmann::json doc = load(path);
  if (std::getenv("GS_RECORD_REGRESSION")) {
    doc["command"] = "GS_RECORD_REGRESSION=1 <build>/tests/validation/validation_" + file;
    doc["note"] =
        "Values produced by the code under test (regression only); the physics is checked "
        "against closed forms in tests/validation.";
    doc["values"][key] = value;
    std::ofstream out(path);
    out << std::setw(2) << doc << '\n';
    if (!out) return ::testing::AssertionFailure() << "cannot write " << path;
    return ::testing::AssertionSuccess();
  }
  if (!doc.contains("values") || !doc["values"].contains(key))
    return ::testing::AssertionFailure()
           << path << " has no recorded value \"" << key
           << "\"; record it with GS_RECORD_REGRESSION=1 (see support/regression.hpp)";
  const double recorded = doc["values"][key].get<double>();
  const double diff = std::abs(value - recorded);
  if (diff <= rel * std::abs(recorded)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << key << ": " << std::setprecision(17) << value << " differs from the recorded "
         << recorded << " by " << diff / std::abs(recorded) << " (relative), above " << rel;
}

}  // namespace gs::validation
