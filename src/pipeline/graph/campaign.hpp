#pragma once
// A workflow expanded into its nodes (docs/workflow-format.md, "Graph"):
//   packing(seed) -> preparation(sigma) -> compression(sigma), shear(sigma) -> moduli(sigma)
//     -> moduli_vs_stress(seed)
//   preparation(sigma) -> sweep(sigma, A, mu) -> spectrum -> peaks -> mode_tracking(sigma, mu)
//     -> hertz_collapse(mu, all sigma); spectrum, peaks -> layer_stats(sigma, mu)
// Each node's key is the SHA-256 of the canonical JSON of {schema, kind, version, params,
// inputs (their keys, in order)}: a Merkle hash, so that a changed parameter changes the key of
// its node and of everything downstream, and nothing else.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "pipeline/graph/stage_kind.hpp"
#include "pipeline/workflow/workflow.hpp"

namespace gs::pipeline {

/// Where a node sits in the campaign (for labels, status and export; not part of the key).
struct NodeCoordinates {
  std::string sweep;  ///< sweep group name, empty for sample nodes
  std::uint64_t seed = 0;
  Real stress = std::numeric_limits<Real>::quiet_NaN();     ///< [Pa]
  Real amplitude = std::numeric_limits<Real>::quiet_NaN();  ///< [m]
  Real friction = std::numeric_limits<Real>::quiet_NaN();   ///< mu_s
};

struct NodeSpec {
  StageKind kind = StageKind::packing;
  std::string label;      ///< unique, human-readable: "sweep/main/s1/100kPa/A=1e-07/mu=0.22"
  nlohmann::json params;  ///< what the stage runs with (and what is hashed)
  /// Settings that do not change results (checkpoint cadence): not hashed.
  nlohmann::json runtime = nlohmann::json::object();
  std::vector<std::size_t> inputs;  ///< indices of the input nodes, in a stage-defined order
  std::string key;                  ///< 64 hex digits
  NodeCoordinates at;
  std::int64_t estimated_steps = 0;  ///< DEM steps (0 for analysis)
  std::int64_t beads = 0;            ///< beads in the state this node advances
  bool dem() const { return is_dem_stage(kind); }
};

struct Campaign {
  std::string name;
  std::vector<NodeSpec> nodes;  ///< topological order: inputs come first
  /// Indices of the nodes that consume node k.
  std::vector<std::vector<std::size_t>> consumers() const;
  /// Index of the node with `label`, or npos.
  std::size_t find(const std::string& label) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/// The key of a node from its kind, parameters and input keys.
std::string node_key(StageKind kind, const nlohmann::json& params,
                     const std::vector<std::string>& input_keys);

Campaign expand(const Workflow& workflow);

/// "100kPa", "1.438MPa": stresses in labels.
std::string stress_label(Real pascal);

}  // namespace gs::pipeline
