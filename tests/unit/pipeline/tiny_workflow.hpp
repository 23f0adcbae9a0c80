#pragma once
// A campaign small enough for unit tests: 100 beads in a 2.5 mm box, two stresses, two
// amplitudes, six frequencies of ten periods. Real DEM stages, a few seconds in all.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace gs::pipeline::test {

inline nlohmann::json tiny_workflow() {
  return nlohmann::json::parse(R"({
    "name": "tiny",
    "samples": {
      "seeds": [3],
      "count": 100,
      "box": {"lx": 2.5e-3, "lz": 2.5e-3, "height": 8e-3},
      "stresses": [1e5, 4e5]
    },
    "preparation": {
      "compaction": {"duration": 3e-3, "servo": {"gain_p": 0.5}},
      "perturbation": {"duration": 1e-3},
      "relaxation": {"duration": 2e-3},
      "checkpoint": {"simulated_time": 5e-4}
    },
    "cycles": {"transit_times": 10, "samples_per_leg": 20},
    "sweeps": [
      {"name": "main", "amplitudes": [2e-7, 2e-6],
       "frequencies": {"from": 1.2e5, "to": 4.2e5, "count": 6},
       "periods": 10, "averaging_periods": 6, "samples_per_period": 20,
       "probe": {"section_thickness": 8e-4}}
    ],
    "analysis": {"peaks": {"omega_max": 1e6}, "tracking": {"max_relative_shift": 0.5}}
  })");
}

/// The tiny campaign at one stress, without cycles, with `frequencies` per sweep.
inline nlohmann::json one_stress_workflow(int frequencies) {
  nlohmann::json doc = tiny_workflow();
  doc["samples"]["stresses"] = {1e5};
  doc["cycles"]["enabled"] = false;
  doc["sweeps"][0]["frequencies"]["count"] = frequencies;
  return doc;
}

/// A fresh, empty directory under the build tree (removed first if it exists).
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(GS_BINARY_DIR) + "/test-output/pipeline/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
  return path;
}

}  // namespace gs::pipeline::test
