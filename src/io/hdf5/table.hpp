#pragma once
// Named-column tables in HDF5, the form in which analysis results are stored: a group holding
// one 1-D float64 dataset per column, each with a "units" attribute (SI text such as "Pa" or
// "m s-1"; "" when not stated), and on the group the column order ("columns", a string array)
// and the common length ("rows", int64). HDF5 lists links alphabetically, hence "columns".

#include <string>
#include <vector>

#include "core/column_table.hpp"
#include "io/hdf5/h5_handle.hpp"

namespace gs::io {

/// Creates group `name` under `parent` holding the table. `units` is empty (no units stated) or
/// one per column. Throws InputError for mismatched sizes, unequal column lengths, duplicate
/// names or names HDF5 cannot hold (empty, ".", or containing '/').
void write_table(const h5::Group& parent, const std::string& name,
                 const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& columns,
                 const std::vector<std::string>& units = {});

/// Reads a group written by write_table, columns in their written order.
ColumnTable read_table(const h5::Group& parent, const std::string& name);

/// A file holding one table at "/<name>", written atomically ("<path>.tmp", then a rename).
void write_table_file(const std::string& path, const std::string& name,
                      const std::vector<std::string>& names,
                      const std::vector<std::vector<double>>& columns,
                      const std::vector<std::string>& units = {});
ColumnTable read_table_file(const std::string& path, const std::string& name);

}  // namespace gs::io
