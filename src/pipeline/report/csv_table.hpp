#pragma once
// CSV files whose numbers read back exactly: doubles in their shortest round-trip form (the
// canonical_double of the cache keys), a missing value as "nan" (and infinities as "inf",
// "-inf"), which pandas, numpy and Python's float() read as such, so that no cell is blank.
// Written atomically.

#include <string>
#include <vector>

namespace gs::pipeline {

class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  /// A row of cells, already formatted (see cell()).
  void add(std::vector<std::string> row);
  void write(const std::string& path) const;
  std::size_t rows() const { return rows_.size(); }

  static std::string cell(double value);
  static std::string cell(const std::string& text);  ///< quoted when it holds , " or newline

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace gs::pipeline
