#include "io/sample_file.hpp"

#include "io/hdf5/checkpoint.hpp"
#include "io/scene_json.hpp"

namespace gs::io {

bool is_scene_file(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

dem::DemState read_sample_file(const std::string& path, nlohmann::json* extra) {
  if (!is_scene_file(path)) return read_checkpoint(path, extra);
  if (extra) *extra = nullptr;
  return load_scene(path).state;
}

}  // namespace gs::io
