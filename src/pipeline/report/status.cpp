#include "pipeline/report/status.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "pipeline/exec/console_observer.hpp"
#include "pipeline/graph/cost.hpp"
#include "pipeline/graph/stage_params.hpp"
#include "pipeline/stages/state_files.hpp"

namespace gs::pipeline {

const char* to_string(NodeState s) {
  static constexpr EnumName<NodeState> kNames[] = {{NodeState::cached, "cached"},
                                                   {NodeState::corrupt, "corrupt"},
                                                   {NodeState::partial, "partial"},
                                                   {NodeState::pending, "pending"}};
  return enum_name(kNames, s);
}

int CampaignStatus::count(NodeState s) const {
  return int(std::ranges::count(nodes, s, &NodeStatus::state));
}

std::string describe_progress(const nlohmann::json& p) {
  if (!p.is_object()) return "checkpoint present";
  const std::string stage = p.value("stage", "");
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", p.value("simulated_time", 0.0));
  if (stage == "sweep")
    return msg("checkpoint after ", p.value("steps_done", 0), "/", p.value("steps_total", 0),
               " frequencies, t = ", t, " s");
  return msg("checkpoint in ", stage, ", t = ", t, " s, step ", p.value("step", 0));
}

CampaignStatus campaign_status(const Campaign& c, const CacheStore& store) {
  CampaignStatus s;
  std::vector<std::int64_t> chain(c.nodes.size(), 0);  // nodes come after their inputs
  for (const NodeSpec& node : c.nodes) {
    NodeStatus st;
    const CacheStore::Check check = store.exists() ? store.check(node.key) : CacheStore::Check{};
    if (check.state == CacheStore::State::valid) {
      st.state = NodeState::cached;
      if (node.dem()) {
        const nlohmann::json m = store.manifest(node.key);
        const double wall = m.value("wall_seconds", 0.0);
        const std::int64_t steps = m.value("dem_steps", std::int64_t(0));
        if (!m.value("resumed", false) && wall > 0 && steps > 0) {
          s.measured_bead_steps += steps * node.beads;
          s.measured_core_seconds += wall * m.value("threads", 1);
          ++s.measured_nodes;
        }
      }
    } else if (check.state == CacheStore::State::corrupt) {
      st.state = NodeState::corrupt;
      st.detail = check.problem + " (it will be recomputed)";
    } else if (std::filesystem::exists(store.partial_dir(node.key) + "/" + kCheckpointFile)) {
      st.state = NodeState::partial;
      st.detail = describe_progress(read_progress(store, node.key));
    }
    s.total_steps += node.estimated_steps;
    s.total_bead_steps += node.estimated_steps * node.beads;
    if (st.state != NodeState::cached) {
      s.remaining_steps += node.estimated_steps;
      s.remaining_bead_steps += node.estimated_steps * node.beads;
    }
    if (node.kind == StageKind::sweep)
      s.stored_values += sweep_stored_values(params::sweep_from_json(node.params));
    std::int64_t& longest = chain[s.nodes.size()];
    for (std::size_t in : node.inputs) longest = std::max(longest, chain[in]);
    if (st.state != NodeState::cached) longest += node.estimated_steps * node.beads;
    s.remaining_chain_bead_steps = std::max(s.remaining_chain_bead_steps, longest);
    s.nodes.push_back(st);
  }
  return s;
}

void print_status(std::FILE* out, const Campaign& c, const CampaignStatus& s, double rate,
                  int threads) {
  std::fprintf(out, "campaign %s: %zu nodes\n", c.name.c_str(), c.nodes.size());
  std::fprintf(out, "%-8s %-12s %18s  %s\n", "state", "key", "est. DEM steps", "node");
  for (std::size_t k = 0; k < c.nodes.size(); ++k) {
    const NodeSpec& n = c.nodes[k];
    const NodeStatus& st = s.nodes[k];
    std::fprintf(out, "%-8s %-12s %18s  %s%s%s\n", to_string(st.state), n.key.substr(0, 12).c_str(),
                 n.dem() ? format_count(n.estimated_steps).c_str() : "-", n.label.c_str(),
                 st.detail.empty() ? "" : "  -- ", st.detail.c_str());
  }
  std::string rate_source = "as given";
  if (rate <= 0) {
    if (s.measured_core_seconds > 0) {
      rate = double(s.measured_bead_steps) / s.measured_core_seconds;
      rate_source = msg("as measured over the ", s.measured_nodes, " computed DEM nodes");
    } else {
      rate = kDefaultBeadStepRate;
      rate_source = "assumed: no DEM node computed yet";
    }
  }
  const double core_seconds = double(s.total_bead_steps) / rate;
  const double remaining = double(s.remaining_bead_steps) / rate;
  std::fprintf(out,
               "nodes: %zu (cached %d, partial %d, pending %d, corrupt %d)\n"
               "sweep series kept in the cache: %s values (%.3g GB)\n",
               c.nodes.size(), s.count(NodeState::cached), s.count(NodeState::partial),
               s.count(NodeState::pending), s.count(NodeState::corrupt),
               format_count(s.stored_values).c_str(), double(s.stored_values) * 8 / 1e9);
  auto hours = [](double seconds) {
    const double h = seconds / 3600;
    if (h >= 100) return format_count(std::llround(h));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", h);
    return std::string(buffer);
  };
  std::fprintf(out,
               "total: %s DEM steps, %s bead-steps, about %s core-hours (%s on %d threads) at "
               "%.3g bead-steps/s per core (%s); still to run: %s DEM steps, about %s "
               "core-hours\n",
               format_count(s.total_steps).c_str(), format_count(s.total_bead_steps).c_str(),
               hours(core_seconds).c_str(), format_duration(core_seconds / threads).c_str(),
               threads, rate, rate_source.c_str(), format_count(s.remaining_steps).c_str(),
               hours(remaining).c_str());
  const double chain = double(s.remaining_chain_bead_steps) / rate;
  std::fprintf(out,
               "wall time still to run on %d threads, or %d cluster jobs of one CPU: about %s; "
               "no number of them does it faster than the longest chain of nodes, %s\n",
               threads, threads, format_duration(std::max(remaining / threads, chain)).c_str(),
               format_duration(chain).c_str());
}

}  // namespace gs::pipeline
