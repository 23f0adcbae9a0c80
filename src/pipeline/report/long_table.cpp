#include "pipeline/report/long_table.hpp"

#include <algorithm>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "pipeline/report/csv_table.hpp"

namespace gs::pipeline {

namespace {

/// "rad s-1" -> "rad_s", "m" -> "m", "" and "1" -> "".
std::string unit_suffix(const std::string& unit) {
  std::istringstream in(unit);
  std::string token, out;
  while (in >> token) {
    if (token.size() > 2 && token.compare(token.size() - 2, 2, "-1") == 0)
      token.resize(token.size() - 2);
    if (token == "1") continue;
    out += (out.empty() ? "" : "_") + token;
  }
  return out;
}

}  // namespace

std::size_t LongTable::column_index(const std::string& name) {
  const auto at = std::find(header_.begin(), header_.end(), name);
  if (at != header_.end()) return std::size_t(at - header_.begin());
  header_.push_back(name);
  return header_.size() - 1;
}

void LongTable::add(const Row& row) {
  std::vector<std::string> cells;
  std::vector<char> seen;
  for (const auto& [name, cell] : row) {
    const std::size_t k = column_index(name);
    if (cells.size() <= k) {
      cells.resize(k + 1, "nan");
      seen.resize(k + 1, 0);
    }
    if (seen[k]) throw InputError(msg("export: column \"", name, "\" appears twice in one row"));
    seen[k] = 1;
    cells[k] = cell;
  }
  rows_.push_back(std::move(cells));
}

void LongTable::write(const std::string& path) const {
  CsvTable out(header_);
  for (std::vector<std::string> r : rows_) {
    r.resize(header_.size(), "nan");
    out.add(std::move(r));
  }
  out.write(path);
}

std::string export_column_name(const std::string& name, const std::string& unit) {
  const std::string suffix = unit_suffix(unit);
  return suffix.empty() ? name : name + "_" + suffix;
}

void append_cells(LongTable::Row& row, const ColumnTable& t, std::size_t r,
                  const std::vector<std::string>& skip, const std::string& prefix) {
  for (std::size_t c = 0; c < t.names.size(); ++c) {
    if (std::find(skip.begin(), skip.end(), t.names[c]) != skip.end()) continue;
    const std::string unit = c < t.units.size() ? t.units[c] : std::string();
    const std::string header = prefix + export_column_name(t.names[c], unit);
    const bool taken =
        std::any_of(row.begin(), row.end(), [&](const auto& cell) { return cell.first == header; });
    if (!taken) row.emplace_back(header, CsvTable::cell(t.columns[c].at(r)));
  }
}

void append_table_rows(LongTable& out, const LongTable::Row& leading, const ColumnTable& t,
                       const std::vector<std::string>& skip, const std::string& prefix) {
  const std::size_t rows = t.columns.empty() ? 0 : t.columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    LongTable::Row row = leading;
    append_cells(row, t, r, skip, prefix);
    out.add(row);
  }
}

}  // namespace gs::pipeline
