#pragma once
// A long-format CSV table built row by row from named cells, for tables whose columns come from
// what the cached nodes stored: a row may bring columns earlier rows lacked (the header is the
// union, in first-seen order), and a cell a row lacks is written "nan", so no cell is blank.

#include <string>
#include <utility>
#include <vector>

#include "io/hdf5/table.hpp"

namespace gs::pipeline {

class LongTable {
 public:
  using Row = std::vector<std::pair<std::string, std::string>>;  ///< (header, cell)

  /// `leading`: the columns every row has (coordinates first), so that a table without rows
  /// still has its header.
  explicit LongTable(std::vector<std::string> leading = {}) : header_(std::move(leading)) {}

  /// Throws InputError when the row names one column twice.
  void add(const Row& row);
  void write(const std::string& path) const;
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::size_t column_index(const std::string& name);
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;  ///< cells by column index; shorter rows padded
};

/// The CSV header of a column: its name with its SI unit appended ("omega", "rad s-1" ->
/// "omega_rad_s"); a dimensionless column ("" or "1") keeps its bare name.
std::string export_column_name(const std::string& name, const std::string& unit);

/// Appends to `row` the cells of row `r` of `t`: every column (named by export_column_name,
/// with `prefix` prepended) except those in `skip` and those whose header `row` already holds.
void append_cells(LongTable::Row& row, const ColumnTable& t, std::size_t r,
                  const std::vector<std::string>& skip = {}, const std::string& prefix = "");

/// Appends one row per row of `t`: the `leading` cells, then every column of `t` (named by
/// export_column_name, with `prefix` prepended) except those in `skip` and those whose header
/// the leading cells already hold.
void append_table_rows(LongTable& out, const LongTable::Row& leading, const ColumnTable& t,
                       const std::vector<std::string>& skip = {}, const std::string& prefix = "");

}  // namespace gs::pipeline
