#include "io/hdf5/checkpoint.hpp"

#include <limits>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/h5_handle.hpp"
#include "io/hdf5/motion_law_h5.hpp"
#include "io/hdf5/state_layout.hpp"

namespace gs::io {

using namespace gs::dem;

namespace {

constexpr const char* kFormatName = "grainsweep-checkpoint";
constexpr const char* kSideName[2] = {"bottom", "top"};

std::vector<std::uint8_t> to_bytes(const std::vector<ContactStatus>& status) {
  std::vector<std::uint8_t> out(status.size());
  for (std::size_t k = 0; k < status.size(); ++k) out[k] = static_cast<std::uint8_t>(status[k]);
  return out;
}

/// Values are range-checked afterwards by check_state_layout.
std::vector<ContactStatus> to_status(const std::vector<std::uint8_t>& bytes) {
  std::vector<ContactStatus> out(bytes.size());
  for (std::size_t k = 0; k < bytes.size(); ++k) out[k] = static_cast<ContactStatus>(bytes[k]);
  return out;
}

/// FNV-1a, 64 bit (Fowler, Noll & Vo). Each step is a bijection of the running hash, so any
/// single changed byte changes the result.
std::int64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return static_cast<std::int64_t>(h);
}

std::int64_t flag(bool value) {
  return value ? 1 : 0;
}

bool read_flag(const h5::Group& g, const char* name) {
  const std::int64_t v = h5::read_int_attribute(g, name);
  if (v != 0 && v != 1)
    h5::fail_plain(g.where(), msg("attribute ", name, " = ", v, ", expected 0 or 1"));
  return v == 1;
}

// --- Writing -----------------------------------------------------------------------------------

void write_material(const h5::Group& root, const Material& m) {
  const h5::Group g = root.create_group("material");
  material_fields(m, [&](const char* name, Real value) { h5::write_attribute(g, name, value); });
}

void write_settings(const h5::Group& root, const DemState& s) {
  const h5::Group settings = root.create_group("settings");
  h5::write_attribute(settings, "dt", s.settings.dt);
  h5::write_attribute(settings, "skin", s.settings.skin);
  h5::write_attribute(settings, "gravity", s.settings.gravity);
  h5::write_attribute(settings, "overlap_limit", s.settings.overlap_limit);
  const h5::Group box = root.create_group("box");
  h5::write_attribute(box, "lx", s.box.lx());
  h5::write_attribute(box, "lz", s.box.lz());
  const h5::Group clock = root.create_group("clock");
  h5::write_attribute(clock, "time", s.time);
  h5::write_attribute(clock, "step", s.step);
  h5::write_attribute(clock, "forces_valid", flag(s.forces_valid));
}

void write_particles(const h5::Group& root, const Particles& p) {
  const h5::Group g = root.create_group("particles");
  h5::write_attribute(g, "count", std::int64_t(p.size()));
  h5::write_array<std::int64_t>(g, "id", p.id);
  h5::write_vectors(g, "position", p.position);
  h5::write_vectors(g, "image", p.image);
  h5::write_vectors(g, "velocity", p.velocity);
  h5::write_vectors(g, "angular_velocity", p.angular_velocity);
  h5::write_vectors(g, "force", p.force);
  h5::write_vectors(g, "torque", p.torque);
  h5::write_array<double>(g, "radius", p.radius);
  h5::write_array<double>(g, "mass", p.mass);
  h5::write_array<double>(g, "inv_mass", p.inv_mass);
  h5::write_array<double>(g, "inv_inertia", p.inv_inertia);
}

void write_pairs(const h5::Group& root, const PairContacts& pairs) {
  const h5::Group g = root.create_group("pairs");
  h5::write_attribute(g, "count", std::int64_t(pairs.size()));
  h5::write_array<Index>(g, "i", pairs.i);
  h5::write_array<Index>(g, "j", pairs.j);
  h5::write_vectors(g, "tangential_displacement", pairs.tangential_displacement);
  h5::write_array<std::uint8_t>(g, "status", to_bytes(pairs.status));
  h5::write_array<Index>(g, "first_of", pairs.first_of);
}

void write_walls(const h5::Group& root, const DemState& s) {
  const h5::Group contacts = root.create_group("wall_contacts");
  const h5::Group walls = root.create_group("walls");
  for (int w = 0; w < 2; ++w) {
    const h5::Group c = contacts.create_group(kSideName[w]);
    h5::write_vectors(c, "tangential_displacement", s.wall_contacts.tangential_displacement[w]);
    h5::write_array<std::uint8_t>(c, "status", to_bytes(s.wall_contacts.status[w]));
    const Wall& wall = s.walls[w];
    const h5::Group g = walls.create_group(kSideName[w]);
    h5::write_attribute(g, "y", wall.y);
    h5::write_attribute(g, "x", wall.x);
    h5::write_attribute(g, "velocity_y", wall.velocity_y);
    h5::write_attribute(g, "velocity_x", wall.velocity_x);
    h5::write_attribute(g, "force", wall.force);
    h5::write_attribute(g, "contacts", std::int64_t(wall.contacts));
    write_motion_law(g, "normal_law", wall.normal_law);
    write_motion_law(g, "tangential_law", wall.tangential_law);
  }
}

void write_neighbor(const h5::Group& root, const DemState& s) {
  const h5::Group g = root.create_group("neighbor");
  h5::write_attribute(g, "list_valid", flag(s.list_valid));
  h5::write_attribute(g, "rebuild_count", s.rebuild_count);
  h5::write_vectors(g, "position_at_build", s.position_at_build);
}

void write_file(const std::string& file, const DemState& s, const nlohmann::json& extra) {
  h5::File f = h5::File::create(file, h5::Format::checksummed);
  {
    const h5::Group root = f.root();
    h5::write_attribute(root, "format", kFormatName);
    h5::write_attribute(root, "schema_version", kCheckpointSchemaVersion);
    h5::write_attribute(root, "creator", "grainsweep");
    // An attribute beyond 64 KiB goes to HDF5's heap for large objects, which carries no
    // checksum; this one covers the text wherever HDF5 puts it.
    const std::string text = extra.dump();
    h5::write_attribute(root, "extra", text);
    h5::write_attribute(root, "extra_checksum", fnv1a64(text));
    write_material(root, s.material);
    write_settings(root, s);
    write_particles(root, s.particles);
    write_pairs(root, s.pairs);
    write_walls(root, s);
    write_neighbor(root, s);
  }
  f.close();
}

// --- Reading -----------------------------------------------------------------------------------

void check_header(const h5::Group& root) {
  if (!h5::has_attribute(root, "format") ||
      h5::read_string_attribute(root, "format") != kFormatName)
    h5::fail_plain(root.where(), msg("not a grainsweep checkpoint (the root attribute format is "
                                     "not \"",
                                     kFormatName, "\")"));
  const std::int64_t version = h5::read_int_attribute(root, "schema_version");
  if (version != kCheckpointSchemaVersion)
    h5::fail_plain(root.where(),
                   msg("checkpoint schema version ", version,
                       " cannot be read: this build reads "
                       "version ",
                       kCheckpointSchemaVersion, " only (docs/checkpoint-format.md)"));
}

Material read_material(const h5::Group& root) {
  const h5::Group g = root.open_group("material");
  Material m;
  material_fields(
      m, [&](const char* name, Real& value) { value = h5::read_double_attribute(g, name); });
  return m;
}

void read_settings(const h5::Group& root, DemState& s) {
  const h5::Group settings = root.open_group("settings");
  s.settings.dt = h5::read_double_attribute(settings, "dt");
  s.settings.skin = h5::read_double_attribute(settings, "skin");
  s.settings.gravity = h5::read_vec3_attribute(settings, "gravity");
  s.settings.overlap_limit = h5::read_double_attribute(settings, "overlap_limit");
  const h5::Group box = root.open_group("box");
  s.box = PeriodicBox(h5::read_double_attribute(box, "lx"), h5::read_double_attribute(box, "lz"));
  const h5::Group clock = root.open_group("clock");
  s.time = h5::read_double_attribute(clock, "time");
  s.step = h5::read_int_attribute(clock, "step");
  s.forces_valid = read_flag(clock, "forces_valid");
}

void read_particles(const h5::Group& root, Particles& p) {
  const h5::Group g = root.open_group("particles");
  const std::int64_t count = h5::read_int_attribute(g, "count");
  if (count < 0) h5::fail_plain(g.where(), msg("count = ", count, " is negative"));
  const std::size_t n = std::size_t(count);
  p.id = h5::read_array<std::int64_t>(g, "id", n);
  p.position = h5::read_vectors<Vec3>(g, "position", n);
  p.image = h5::read_vectors<Vec3i>(g, "image", n);
  p.velocity = h5::read_vectors<Vec3>(g, "velocity", n);
  p.angular_velocity = h5::read_vectors<Vec3>(g, "angular_velocity", n);
  p.force = h5::read_vectors<Vec3>(g, "force", n);
  p.torque = h5::read_vectors<Vec3>(g, "torque", n);
  p.radius = h5::read_array<double>(g, "radius", n);
  p.mass = h5::read_array<double>(g, "mass", n);
  p.inv_mass = h5::read_array<double>(g, "inv_mass", n);
  p.inv_inertia = h5::read_array<double>(g, "inv_inertia", n);
}

void read_pairs(const h5::Group& root, PairContacts& pairs) {
  const h5::Group g = root.open_group("pairs");
  const std::int64_t count = h5::read_int_attribute(g, "count");
  if (count < 0) h5::fail_plain(g.where(), msg("count = ", count, " is negative"));
  const std::size_t m = std::size_t(count);
  pairs.i = h5::read_array<Index>(g, "i", m);
  pairs.j = h5::read_array<Index>(g, "j", m);
  pairs.tangential_displacement = h5::read_vectors<Vec3>(g, "tangential_displacement", m);
  pairs.status = to_status(h5::read_array<std::uint8_t>(g, "status", m));
  pairs.first_of = h5::read_array<Index>(g, "first_of");
}

void read_walls(const h5::Group& root, DemState& s) {
  const h5::Group contacts = root.open_group("wall_contacts");
  const h5::Group walls = root.open_group("walls");
  for (int w = 0; w < 2; ++w) {
    const h5::Group c = contacts.open_group(kSideName[w]);
    s.wall_contacts.tangential_displacement[w] =
        h5::read_vectors<Vec3>(c, "tangential_displacement");
    s.wall_contacts.status[w] = to_status(h5::read_array<std::uint8_t>(
        c, "status", s.wall_contacts.tangential_displacement[w].size()));
    Wall& wall = s.walls[w];
    const h5::Group g = walls.open_group(kSideName[w]);
    wall.y = h5::read_double_attribute(g, "y");
    wall.x = h5::read_double_attribute(g, "x");
    wall.velocity_y = h5::read_double_attribute(g, "velocity_y");
    wall.velocity_x = h5::read_double_attribute(g, "velocity_x");
    wall.force = h5::read_vec3_attribute(g, "force");
    const std::int64_t touching = h5::read_int_attribute(g, "contacts");
    if (touching < 0 || touching > std::numeric_limits<Index>::max())
      h5::fail_plain(g.where(), msg("contacts = ", touching, " is out of range"));
    wall.contacts = Index(touching);
    wall.normal_law = read_motion_law(g, "normal_law");
    wall.tangential_law = read_motion_law(g, "tangential_law");
  }
}

void read_neighbor(const h5::Group& root, DemState& s) {
  const h5::Group g = root.open_group("neighbor");
  s.list_valid = read_flag(g, "list_valid");
  s.rebuild_count = h5::read_int_attribute(g, "rebuild_count");
  s.position_at_build = h5::read_vectors<Vec3>(g, "position_at_build");
}

}  // namespace

void write_checkpoint(const std::string& path, const DemState& state, const nlohmann::json& extra) {
  check_state_layout(state, path);
  // Loads come from a scene (scene-format.md), which runs without checkpoints; refusing them here
  // keeps a resumed run from silently losing them.
  if (!state.loads.empty())
    throw InputError(msg(path,
                         ": a checkpoint does not hold external forces or force "
                         "constraints, and this state has them"));
  const auto lock = h5::lock_library();
  write_atomically(path, [&](const std::string& file) { write_file(file, state, extra); });
}

DemState read_checkpoint(const std::string& path, nlohmann::json* extra) {
  const auto lock = h5::lock_library();
  h5::File f = h5::File::open_read_only(path);
  DemState s;
  {
    const h5::Group root = f.root();
    check_header(root);
    s.material = read_material(root);
    read_settings(root, s);
    read_particles(root, s.particles);
    read_pairs(root, s.pairs);
    read_walls(root, s);
    read_neighbor(root, s);
    // Checked even when the caller does not want it: a corrupt file is refused as a whole.
    const std::string text = h5::read_string_attribute(root, "extra");
    if (h5::read_int_attribute(root, "extra_checksum") != fnv1a64(text))
      h5::fail_plain(root.where(), "attribute extra does not match its checksum (corrupt file)");
    nlohmann::json parsed;
    try {
      parsed = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      h5::fail_plain(root.where(), msg("attribute extra is not valid JSON: ", e.what()));
    }
    if (extra) *extra = std::move(parsed);
  }
  f.close();
  check_state_layout(s, path);
  return s;
}

}  // namespace gs::io
