#include "io/scene_writer.hpp"

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_contacts.hpp"

namespace gs::io {

namespace {
Json vec(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}
}  // namespace

Json scene_json(const dem::DemState& s, std::int64_t steps, int threads,
                const std::string& description) {
  const dem::Material& m = s.material;
  Json doc;
  doc["description"] = description;
  dem::material_fields(m, [&](const char* key, Real value) { doc["material"][key] = value; });
  doc["box"] = {{"lx", s.box.lx()}, {"lz", s.box.lz()}};
  doc["walls"] = {{"bottom", {{"y", s.walls[0].y}}}, {"top", {{"y", s.walls[1].y}}}};
  for (int side = 0; side < 2; ++side) {
    Json& wall = doc["walls"][wall_name(side)];
    if (s.walls[side].velocity_y != 0) wall["velocity_y"] = s.walls[side].velocity_y;
    if (s.walls[side].velocity_x != 0) wall["velocity_x"] = s.walls[side].velocity_x;
  }
  doc["dt"] = s.settings.dt;
  doc["skin"] = s.settings.skin;
  doc["overlap_limit"] = s.settings.overlap_limit;
  doc["steps"] = steps;
  doc["threads"] = threads;
  Json list = Json::array();
  const dem::Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k)
    list.push_back({{"id", p.id[k]},
                    {"radius", p.radius[k]},
                    {"position", vec(p.position[k])},
                    {"velocity", vec(p.velocity[k])},
                    {"angular_velocity", vec(p.angular_velocity[k])}});
  doc["particles"] = std::move(list);
  write_bead_references(s, doc);
  return doc;
}

void write_json_file(const std::string& path, const Json& document) {
  write_text_atomically(path, document.dump(1) + '\n');
}

}  // namespace gs::io
