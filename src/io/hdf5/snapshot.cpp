#include "io/hdf5/snapshot.hpp"

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/h5_handle.hpp"
#include "io/hdf5/state_layout.hpp"

namespace gs::io {

using namespace gs::dem;

namespace {

constexpr const char* kCreatorVersion = "0.1.0";

/// The frame's step and time, written once and hard-linked into every element (H5MD allows
/// elements sampled together to share them).
class FrameClock {
 public:
  FrameClock(const h5::Group& holder, const DemState& s)
      : step_(h5::write_array<std::int64_t>(holder, "step",
                                            std::span<const std::int64_t>(&s.step, 1))),
        time_(h5::write_array<double>(holder, "time", std::span<const double>(&s.time, 1))) {
    h5::write_attribute(time_, "unit", "s");
  }
  void link_into(const h5::Group& element) const {
    element.link("step", step_);
    element.link("time", time_);
  }

 private:
  h5::Dataset step_, time_;
};

/// value: 1 x N x 3, the single frame of an N x 3 quantity.
template <class V>
void write_vector_value(const h5::Group& element, const std::vector<V>& values, const char* unit) {
  using Scalar = typename V::Scalar;
  std::vector<Scalar> flat(3 * values.size());
  for (std::size_t k = 0; k < values.size(); ++k)
    for (int c = 0; c < 3; ++c) flat[3 * k + c] = values[k][c];
  const h5::Dataset value =
      h5::write_array_nd<Scalar>(element, "value", flat, {1, hsize_t(values.size()), 3});
  if (*unit) h5::write_attribute(value, "unit", unit);
}

template <class V>
void write_vector_element(const h5::Group& parent, const std::string& name,
                          const std::vector<V>& values, const char* unit, const FrameClock& clock) {
  const h5::Group element = parent.create_group(name);
  write_vector_value(element, values, unit);
  clock.link_into(element);
}

template <class T>
void write_scalar_element(const h5::Group& parent, const std::string& name,
                          const std::vector<T>& values, const char* unit, const FrameClock& clock) {
  const h5::Group element = parent.create_group(name);
  const h5::Dataset value =
      h5::write_array_nd<T>(element, "value", values, {1, hsize_t(values.size())});
  if (*unit) h5::write_attribute(value, "unit", unit);
  clock.link_into(element);
}

void write_observable(const h5::Group& observables, const std::string& name, double v,
                      const char* unit, const FrameClock& clock) {
  const h5::Group element = observables.create_group(name);
  const double value[1] = {v};
  h5::write_attribute(h5::write_array<double>(element, "value", value), "unit", unit);
  clock.link_into(element);
}

void write_h5md(const std::string& file, const DemState& s, const SnapshotInfo& info) {
  h5::File f = h5::File::create(file, h5::Format::compatible);
  {
    const h5::Group root = f.root();
    const h5::Group h5md = root.create_group("h5md");
    const std::int64_t version[2] = {1, 1};
    h5::write_attribute(h5md, "version", std::span<const std::int64_t>(version));
    h5::write_attribute(h5md.create_group("author"), "name", info.author);
    const h5::Group creator = h5md.create_group("creator");
    h5::write_attribute(creator, "name", "grainsweep");
    h5::write_attribute(creator, "version", kCreatorVersion);
    const h5::Group units = h5md.create_group("modules").create_group("units");
    const std::int64_t units_version[2] = {1, 0};
    h5::write_attribute(units, "version", std::span<const std::int64_t>(units_version));
    h5::write_attribute(units, "system", "SI");

    const h5::Group all = root.create_group("particles").create_group("all");
    const h5::Group box = all.create_group("box");
    h5::write_attribute(box, "dimension", std::int64_t(3));
    h5::write_attribute(box, "boundary", std::vector<std::string>{"periodic", "none", "periodic"});
    const double edges[3] = {s.box.lx(), s.walls[1].y - s.walls[0].y, s.box.lz()};
    const double offset[3] = {0.0, s.walls[0].y, 0.0};
    h5::write_attribute(h5::write_array<double>(box, "edges", edges), "unit", "m");
    h5::write_attribute(h5::write_array<double>(box, "offset", offset), "unit", "m");

    const Particles& p = s.particles;
    const h5::Group position = all.create_group("position");
    const FrameClock clock(position, s);
    write_vector_value(position, p.position, "m");
    write_vector_element(all, "velocity", p.velocity, "m s-1", clock);
    write_vector_element(all, "angular_velocity", p.angular_velocity, "rad s-1", clock);
    write_vector_element(all, "image", p.image, "", clock);
    write_scalar_element(all, "radius", p.radius, "m", clock);
    write_scalar_element(all, "id", p.id, "", clock);

    const h5::Group observables = root.create_group("observables");
    const WallStresses stress = wall_stresses(s);
    const char* side[2] = {"bottom", "top"};
    for (int w = 0; w < 2; ++w) {
      const std::string prefix = std::string("wall_") + side[w];
      write_observable(observables, prefix + "_y", s.walls[w].y, "m", clock);
      write_observable(observables, prefix + "_x", s.walls[w].x, "m", clock);
      write_observable(observables, prefix + "_normal_stress", stress.normal[w], "Pa", clock);
      write_observable(observables, prefix + "_shear_stress", stress.shear[w], "Pa", clock);
    }
  }
  f.close();
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// An N x cols (cols 0: N) view of the single frame of a 1 x N [x cols] dataset.
std::string frame_item(const std::string& h5_name, const std::string& dataset, std::size_t n,
                       std::size_t cols, const char* number_type, int precision) {
  const std::string view = cols ? msg(n, " ", cols) : msg(n);
  const std::string stored = cols ? msg("1 ", n, " ", cols) : msg("1 ", n);
  const std::string start = cols ? "0 0 0" : "0 0", stride = cols ? "1 1 1" : "1 1";
  const std::string rank = cols ? "3" : "2";
  return msg("        <DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"", view,
             "\">\n          <DataItem Dimensions=\"3 ", rank, "\" Format=\"XML\">", start, "  ",
             stride, "  ", stored, "</DataItem>\n          <DataItem Dimensions=\"", stored,
             "\" NumberType=\"", number_type, "\" Precision=\"", precision, "\" Format=\"HDF\">",
             xml_escape(h5_name), ":", dataset, "</DataItem>\n        </DataItem>\n");
}

void write_xdmf(const std::string& file, const std::string& h5_path, const DemState& s) {
  // The sidecar names the HDF5 file relative to itself, so the pair can be moved together.
  const std::string h5_name = std::filesystem::path(h5_path).filename().string();
  const std::size_t n = s.particles.size();
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw InputError(msg(file, ": cannot create the XDMF file"));
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"2.0\">\n  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Uniform\">\n"
      << msg("      <Time Value=\"", s.time, "\"/>\n")
      << msg("      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"", n,
             "\" NodesPerElement=\"1\"/>\n")
      << "      <Geometry GeometryType=\"XYZ\">\n"
      << frame_item(h5_name, "/particles/all/position/value", n, 3, "Float", 8)
      << "      </Geometry>\n";
  struct Field {
    const char* name;
    const char* kind;
    std::size_t cols;
    const char* number_type;
  };
  const Field fields[] = {{"radius", "Scalar", 0, "Float"},
                          {"velocity", "Vector", 3, "Float"},
                          {"angular_velocity", "Vector", 3, "Float"},
                          {"id", "Scalar", 0, "Int"}};
  for (const Field& f : fields)
    out << "      <Attribute Name=\"" << f.name << "\" AttributeType=\"" << f.kind
        << "\" Center=\"Node\">\n"
        << frame_item(h5_name, msg("/particles/all/", f.name, "/value"), n, f.cols, f.number_type,
                      8)
        << "      </Attribute>\n";
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  out.close();
  if (!out) throw InputError(msg(file, ": cannot write the XDMF file"));
}

}  // namespace

std::string xdmf_path(const std::string& h5_path) {
  const std::string suffix = ".h5";
  if (h5_path.size() > suffix.size() &&
      h5_path.compare(h5_path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return h5_path.substr(0, h5_path.size() - suffix.size()) + ".xdmf";
  return h5_path + ".xdmf";
}

void write_snapshot(const std::string& path, const DemState& state, const SnapshotInfo& info) {
  check_state_layout(state, path);
  const auto lock = h5::lock_library();
  write_atomically(
      {{path, [&](const std::string& file) { write_h5md(file, state, info); }},
       {xdmf_path(path), [&](const std::string& file) { write_xdmf(file, path, state); }}});
}

}  // namespace gs::io
