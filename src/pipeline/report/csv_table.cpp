#include "pipeline/report/csv_table.hpp"

#include <cmath>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "pipeline/hash/canonical_json.hpp"

namespace gs::pipeline {

void CsvTable::add(std::vector<std::string> row) {
  GS_ASSERT(row.size() == header_.size(), "CSV row of ", row.size(), " cells for ", header_.size(),
            " columns");
  rows_.push_back(std::move(row));
}

std::string CsvTable::cell(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return canonical_double(value);
}

std::string CsvTable::cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void CsvTable::write(const std::string& path) const {
  io::CsvWriter out(path, header_);
  for (const auto& r : rows_) out.cells(r);
  out.close();
}

}  // namespace gs::pipeline
