#pragma once
// A table of named double columns of equal length, each with its SI unit: the one form in which
// the analysis results give their data, the cache's artifacts store their HDF5 tables
// (io/hdf5/table.hpp) and the export reads them, so that a unit stated where a column is made
// reaches the exported CSV's header. Units are text such as "Pa" or "rad s-1"; "" where the
// column is dimensionless or its unit is not stated. Missing values are NaN.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace gs {

struct ColumnTable {
  std::vector<std::string> names;
  std::vector<std::string> units;  ///< one per column
  std::vector<std::vector<double>> columns;

  /// Appends a column; every column must have the same number of rows and its own name.
  void add_column(std::string name, std::vector<double> values, std::string unit = "") {
    GS_ASSERT(!has_column(name), "duplicate column ", name);
    GS_ASSERT(columns.empty() || values.size() == rows(), "column ", name, " has ", values.size(),
              " rows, the table has ", rows());
    names.push_back(std::move(name));
    units.push_back(std::move(unit));
    columns.push_back(std::move(values));
  }
  /// Appends a one-row column, for results that are a set of scalars.
  void add_scalar(std::string name, double value, std::string unit = "") {
    add_column(std::move(name), {value}, std::move(unit));
  }

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  std::size_t cols() const { return columns.size(); }
  bool has_column(std::string_view name) const {
    return std::find(names.begin(), names.end(), name) != names.end();
  }
  /// The column called `name`; throws InputError naming the table's columns if absent.
  const std::vector<double>& column(std::string_view name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError(msg("no column \"", name, "\" in a table with columns ", known));
    }
    return columns[std::size_t(it - names.begin())];
  }
};

}  // namespace gs
