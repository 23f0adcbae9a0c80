#pragma once
// What a node produces: a small JSON summary and named tables of double columns, stored as
// data.h5 in the node's cache entry (/summary: the JSON text as bytes; /tables/<name>: one
// io::write_table group each). DEM nodes also store their final state (state.h5, checkpoint
// schema) and, for preparation, a snapshot (snapshot.h5 + snapshot.xdmf).

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "io/hdf5/table.hpp"

namespace gs::pipeline {

struct Artifact {
  nlohmann::json summary = nlohmann::json::object();
  std::vector<std::pair<std::string, ColumnTable>> tables;

  /// Appends a table; all columns must have the same length.
  void add_table(std::string name, ColumnTable table) {
    tables.emplace_back(std::move(name), std::move(table));
  }
  /// The table called `name`; throws gs::InputError when absent.
  const ColumnTable& table(const std::string& name) const;
  bool has_table(const std::string& name) const;
};

/// Writes data.h5 at `path` (atomically) / reads it back.
void write_artifact_file(const std::string& path, const Artifact& artifact);
Artifact read_artifact_file(const std::string& path);

}  // namespace gs::pipeline
