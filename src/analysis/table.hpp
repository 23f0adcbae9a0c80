#pragma once
// A table of named double columns of equal length: the plain form in which every analysis
// result exposes its data, so that the io layer can write it as an HDF5 table (and the workflow
// engine cache it) without knowing the result types. Missing values are NaN.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gs::analysis {

class Table {
 public:
  /// Appends a column; every column must have the same number of rows.
  void add_column(std::string name, std::vector<double> values);

  /// Appends a one-row column, for results that are a set of scalars.
  void add_scalar(std::string name, double value) { add_column(std::move(name), {value}); }

  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  std::size_t cols() const { return columns_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& column(std::size_t i) const { return columns_.at(i); }

  /// The column called `name`; throws gs::InputError naming the known columns if absent.
  const std::vector<double>& column(std::string_view name) const;
  bool has_column(std::string_view name) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace gs::analysis
