#include "pipeline/store/artifact.hpp"

#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "io/hdf5/h5_handle.hpp"

namespace gs::pipeline {

const ColumnTable& Artifact::table(const std::string& name) const {
  for (const auto& [n, t] : tables)
    if (n == name) return t;
  std::string names;
  for (const auto& [n, t] : tables) names += (names.empty() ? "" : ", ") + n;
  throw InputError(msg("the artifact has no table \"", name, "\" (it has: ", names, ")"));
}

bool Artifact::has_table(const std::string& name) const {
  for (const auto& [n, t] : tables)
    if (n == name) return true;
  return false;
}

void write_artifact_file(const std::string& path, const Artifact& a) {
  io::write_atomically(path, [&](const std::string& temporary) {
    auto lock = io::h5::lock_library();
    io::h5::File file = io::h5::File::create(temporary, io::h5::Format::checksummed);
    {  // every group is closed before the file
      const io::h5::Group root = file.root();
      const std::string text = a.summary.dump();
      io::h5::write_array<std::uint8_t>(
          root, "summary",
          std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()),
                                        text.size()));
      const io::h5::Group tables = root.create_group("tables");
      std::vector<std::string> order;
      for (const auto& [name, t] : a.tables) {
        io::write_table(tables, name, t.names, t.columns, t.units);
        order.push_back(name);
      }
      if (!order.empty()) io::h5::write_attribute(tables, "order", order);
    }
    file.close();
  });
}

Artifact read_artifact_file(const std::string& path) {
  auto lock = io::h5::lock_library();
  io::h5::File file = io::h5::File::open_read_only(path);
  const io::h5::Group root = file.root();
  Artifact a;
  const std::vector<std::uint8_t> bytes = io::h5::read_array<std::uint8_t>(root, "summary");
  try {
    a.summary = nlohmann::json::parse(bytes.begin(), bytes.end());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(msg(path, ": /summary is not valid JSON (", e.what(), ")"));
  }
  const io::h5::Group tables = root.open_group("tables");
  if (io::h5::has_attribute(tables, "order"))
    for (const std::string& name : io::h5::read_string_array_attribute(tables, "order"))
      a.add_table(name, io::read_table(tables, name));
  return a;
}

}  // namespace gs::pipeline
