#include "pipeline/report/csv_table.hpp"

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "io/atomic_write.hpp"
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
  io::write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    auto line = [&](const std::vector<std::string>& cells) {
      for (std::size_t k = 0; k < cells.size(); ++k) out << (k ? "," : "") << cells[k];
      out << '\n';
    };
    line(header_);
    for (const auto& r : rows_) line(r);
    if (!out.flush()) throw InputError(msg("cannot write ", temporary));
  });
}

}  // namespace gs::pipeline
