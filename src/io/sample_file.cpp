#include "io/sample_file.hpp"

#include "io/hdf5/checkpoint.hpp"
#include "io/scene_json.hpp"

namespace gs::io {

dem::DemState read_sample_file(const std::string& path, nlohmann::json* extra) {
  const bool scene = path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  if (!scene) return read_checkpoint(path, extra);
  if (extra) *extra = nullptr;
  return load_scene(path).state;
}

}  // namespace gs::io
