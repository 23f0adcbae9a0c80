#include "analysis/table.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace gs::analysis {

void Table::add_column(std::string name, std::vector<double> values) {
  GS_ASSERT(!has_column(name), "duplicate column ", name);
  GS_ASSERT(columns_.empty() || values.size() == rows(), "column ", name, " has ", values.size(),
            " rows, table has ", rows());
  names_.push_back(std::move(name));
  columns_.push_back(std::move(values));
}

bool Table::has_column(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& Table::column(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "" : ", ") + n;
    throw InputError(
        msg("The table has no column named '", name, "'; its columns are: ", known, "."));
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

}  // namespace gs::analysis
