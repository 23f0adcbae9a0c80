#include "io/hdf5/table.hpp"

#include <set>

#include "core/error.hpp"
#include "io/atomic_write.hpp"

namespace gs::io {

namespace {

void check_table(const h5::Where& where, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& units) {
  if (columns.size() != names.size())
    h5::fail_plain(where, msg(names.size(), " column names for ", columns.size(), " columns"));
  if (!units.empty() && units.size() != names.size())
    h5::fail_plain(where, msg(units.size(), " units for ", names.size(),
                              " columns; give one per column or none"));
  std::set<std::string> seen;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& name = names[k];
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
      h5::fail_plain(where, msg("column ", k, " is named \"", name,
                                "\"; a column name must be non-empty, not \".\", and without '/'"));
    if (!seen.insert(name).second)
      h5::fail_plain(where, msg("column name \"", name, "\" appears twice"));
    if (columns[k].size() != columns.front().size())
      h5::fail_plain(where, msg("column \"", name, "\" has ", columns[k].size(), " rows, column \"",
                                names.front(), "\" has ", columns.front().size()));
  }
}

}  // namespace

void write_table(const h5::Group& parent, const std::string& name,
                 const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& units) {
  const auto lock = h5::lock_library();
  check_table(parent.where().child(name), names, columns, units);
  const h5::Group g = parent.create_group(name);
  h5::write_attribute(g, "columns", names);
  h5::write_attribute(g, "rows", std::int64_t(columns.empty() ? 0 : columns.front().size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const h5::Dataset d = h5::write_array<double>(g, names[k], columns[k]);
    h5::write_attribute(d, "units", units.empty() ? std::string() : units[k]);
  }
}

ColumnTable read_table(const h5::Group& parent, const std::string& name) {
  const auto lock = h5::lock_library();
  const h5::Group g = parent.open_group(name);
  ColumnTable table;
  table.names = h5::read_string_array_attribute(g, "columns");
  const std::int64_t rows = h5::read_int_attribute(g, "rows");
  if (rows < 0) h5::fail_plain(g.where(), msg("rows = ", rows, " is negative"));
  for (const std::string& column : table.names) {
    table.columns.push_back(h5::read_array<double>(g, column, std::size_t(rows)));
    table.units.push_back(h5::read_string_attribute(g.open_dataset(column), "units"));
  }
  return table;
}

void write_table_file(const std::string& path, const std::string& name,
                      const std::vector<std::string>& names,
                      const std::vector<std::vector<double>>& columns,
                      const std::vector<std::string>& units) {
  const auto lock = h5::lock_library();
  check_table(h5::Where{path, "/" + name}, names, columns, units);
  write_atomically(path, [&](const std::string& file) {
    h5::File f = h5::File::create(file, h5::Format::checksummed);
    write_table(f.root(), name, names, columns, units);
    f.close();
  });
}

ColumnTable read_table_file(const std::string& path, const std::string& name) {
  const auto lock = h5::lock_library();
  h5::File f = h5::File::open_read_only(path);
  ColumnTable table = read_table(f.root(), name);
  f.close();
  return table;
}

}  // namespace gs::io
