#include "pipeline/graph/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/error.hpp"
#include "pipeline/graph/cost.hpp"
#include "pipeline/graph/stage_params.hpp"
#include "pipeline/hash/canonical_json.hpp"
#include "pipeline/hash/sha256.hpp"

namespace gs::pipeline {

using Json = nlohmann::json;

std::string node_key(StageKind kind, const Json& params, const std::vector<std::string>& inputs) {
  const Json record = {{"schema", kKeySchemaVersion},
                       {"kind", to_string(kind)},
                       {"version", stage_version(kind)},
                       {"params", params},
                       {"inputs", inputs}};
  return sha256_hex(canonical_dump(record));
}

std::string stress_label(Real pascal) {
  char buffer[48];
  if (pascal >= 1e6)
    std::snprintf(buffer, sizeof buffer, "%.6gMPa", pascal / 1e6);
  else
    std::snprintf(buffer, sizeof buffer, "%.6gkPa", pascal / 1e3);
  return buffer;
}

std::vector<std::vector<std::size_t>> Campaign::consumers() const {
  std::vector<std::vector<std::size_t>> out(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (std::size_t in : nodes[k].inputs) out[in].push_back(k);
  return out;
}

std::size_t Campaign::find(const std::string& label) const {
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (nodes[k].label == label) return k;
  return npos;
}

namespace {

std::string g(Real x) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

const char* axis_name(StrainAxisChoice a) {
  return a == StrainAxisChoice::local_strain ? "local_strain" : "drive_strain";
}

class Builder {
 public:
  explicit Builder(Campaign& c) : c_(c) {}

  /// Adds a node (or returns the existing one with the same key: two sweep groups asking for the
  /// same computation share it).
  std::size_t add(StageKind kind, std::string label, Json params, std::vector<std::size_t> inputs,
                  NodeCoordinates at, std::int64_t steps = 0, std::int64_t beads = 0) {
    std::vector<std::string> input_keys;
    for (std::size_t in : inputs) input_keys.push_back(c_.nodes[in].key);
    const std::string key = node_key(kind, params, input_keys);
    if (auto it = by_key_.find(key); it != by_key_.end()) return it->second;
    if (!labels_.insert(label).second)
      throw InputError(msg("two different nodes would both be called \"", label,
                           "\"; make the stresses, amplitudes or friction values of the "
                           "workflow differ in their first 6 significant digits"));
    NodeSpec n;
    n.kind = kind;
    n.label = std::move(label);
    n.params = std::move(params);
    n.inputs = std::move(inputs);
    n.key = key;
    n.at = std::move(at);
    n.estimated_steps = steps;
    n.beads = beads;
    c_.nodes.push_back(std::move(n));
    by_key_[key] = c_.nodes.size() - 1;
    return c_.nodes.size() - 1;
  }

 private:
  Campaign& c_;
  std::map<std::string, std::size_t> by_key_;
  std::set<std::string> labels_;
};

}  // namespace

Campaign expand(const Workflow& w) {
  Campaign c;
  c.name = w.name;
  Builder b(c);
  const AnalysisSpec& an = w.analysis;
  const Real dt = w.samples.packing.settings.dt;
  const std::int64_t beads = w.samples.packing.count;

  for (std::uint64_t seed : w.samples.seeds) {
    const bool from_file = !w.samples.checkpoint.empty();
    const std::string s = from_file ? "file" : "s" + std::to_string(seed);
    protocols::PackingParams packing = w.samples.packing;
    packing.seed = seed;
    NodeCoordinates at_seed;
    at_seed.seed = seed;
    const std::size_t pack = from_file
                                 ? Campaign::npos
                                 : b.add(StageKind::packing, "packing/" + s,
                                         params::packing_to_json(packing), {}, at_seed, 0, beads);

    std::map<Real, std::size_t> prepared, moduli_at;
    std::vector<std::size_t> moduli_nodes;
    for (Real sigma : w.samples.stresses) {
      NodeCoordinates at = at_seed;
      at.stress = sigma;
      const std::string where = s + "/" + stress_label(sigma);
      std::size_t p;
      if (from_file) {
        // Keyed by the file's bytes, not its name; the path only says where to read them.
        p = b.add(StageKind::sample_file, "sample-file/" + where,
                  {{"sha256", w.samples.checkpoint_sha256}, {"stress", sigma}}, {}, at, 0, beads);
        c.nodes[p].runtime = {{"path", w.samples.checkpoint}};
      } else {
        params::Preparation prep{w.preparation.compaction, w.preparation.perturbation,
                                 w.preparation.relaxation};
        prep.compaction.stress = prep.perturbation.stress = prep.relaxation.stress = sigma;
        p = b.add(StageKind::preparation, "preparation/" + where, params::preparation_to_json(prep),
                  {pack}, at, preparation_steps(prep, dt), beads);
        c.nodes[p].runtime = {
            {"checkpoint_simulated_time", w.preparation.checkpoint_simulated_time},
            {"checkpoint_wall_time", w.preparation.checkpoint_wall_time}};
      }
      prepared[sigma] = p;
      if (w.cycles.enabled) {
        const std::int64_t cost = cycle_steps(w.cycles.params, packing, sigma);
        const Json cycle = params::cycle_to_json(w.cycles.params);
        const std::size_t comp = b.add(StageKind::compression, "compression/" + where,
                                       {{"cycle", cycle}}, {p}, at, cost, beads);
        const std::size_t shear =
            b.add(StageKind::shear, "shear/" + where, {{"cycle", cycle}}, {p}, at, cost, beads);
        const Json relation = std::string(analysis::to_string(an.moduli_relation));
        const Json shear_relation = std::string(analysis::to_string(an.shear_relation));
        moduli_nodes.push_back(b.add(StageKind::moduli, "moduli/" + where,
                                     {{"relation", relation}, {"shear_relation", shear_relation}},
                                     {comp, shear}, at));
        moduli_at[sigma] = moduli_nodes.back();
      }
    }
    if (!moduli_nodes.empty())
      b.add(StageKind::moduli_vs_stress, "moduli-vs-stress/" + s,
            {{"confidence", an.power_law_confidence}}, moduli_nodes, at_seed);

    // Per friction coefficient, one tracked-modes node per stress over all sweep groups (the
    // first group at a stress gives it), for the collapse.
    std::map<Real, std::map<Real, std::size_t>> tracked_by_friction;
    for (const SweepSpec& sw : w.sweeps) {
      if (std::find(sw.seeds.begin(), sw.seeds.end(), seed) == sw.seeds.end()) continue;
      for (Real mu : sw.friction) {
        std::map<Real, std::size_t>& tracked = tracked_by_friction[mu];
        for (Real sigma : sw.stresses) {
          std::vector<std::size_t> spectra, peak_nodes;
          for (Real amplitude : sw.amplitudes) {
            NodeCoordinates at{sw.name, seed, sigma, amplitude, mu};
            const std::string where = sw.name + "/" + s + "/" + stress_label(sigma) +
                                      "/A=" + g(amplitude) + "/mu=" + g(mu);
            params::Sweep sp{sw.step, sw.omegas, mu, sw.series, sw.dt, sw.refinement};
            sp.step.stress = sigma;
            sp.step.amplitude = amplitude;
            const std::size_t sweep =
                b.add(StageKind::sweep, "sweep/" + where, params::sweep_to_json(sp),
                      {prepared.at(sigma)}, at, sweep_steps(sp, sp.dt > 0 ? sp.dt : dt), beads);
            c.nodes[sweep].runtime = {{"checkpoint_every", sw.checkpoint_every}};
            const std::size_t spectrum = b.add(
                StageKind::spectrum, "spectrum/" + where,
                {{"harmonics", an.harmonics},
                 {"edge", an.edge == analysis::EdgeMode::Trim ? "trim" : "linear_extrapolate"}},
                {sweep}, at);
            Json peak_params = params::peaks_to_json(an.peaks);
            peak_params["include_unconfined"] = an.include_unconfined;
            const std::size_t peaks =
                b.add(StageKind::peaks, "peaks/" + where, peak_params, {spectrum}, at);
            b.add(StageKind::mode_shapes, "mode-shapes/" + where,
                  {{"harmonics", an.harmonics},
                   {"edge", an.edge == analysis::EdgeMode::Trim ? "trim" : "linear_extrapolate"},
                   {"include_unconfined", an.include_unconfined}},
                  {sweep, peaks}, at);
            spectra.push_back(spectrum);
            peak_nodes.push_back(peaks);
          }
          NodeCoordinates at{sw.name, seed, sigma, std::nan(""), mu};
          const std::string where = sw.name + "/" + s + "/" + stress_label(sigma) + "/mu=" + g(mu);
          const std::size_t modes = b.add(StageKind::mode_tracking, "modes/" + where,
                                          {{"max_relative_shift", an.tracking.max_relative_shift},
                                           {"softening", params::softening_to_json(an.softening)},
                                           {"softening_axis", axis_name(an.softening_axis)}},
                                          peak_nodes, at);
          tracked.emplace(sigma, modes);
          std::vector<std::size_t> modulus_inputs{modes, prepared.at(sigma)};
          if (moduli_at.count(sigma)) modulus_inputs.push_back(moduli_at.at(sigma));
          b.add(StageKind::resonance_modulus, "resonance-modulus/" + where,
                {{"density_grain", w.samples.packing.material.density}, {"quarter_wavelengths", 2}},
                modulus_inputs, at);
          std::vector<std::size_t> layer_inputs{modes};
          layer_inputs.insert(layer_inputs.end(), spectra.begin(), spectra.end());
          b.add(StageKind::layer_stats, "layer/" + where,
                {{"mode", an.hertz_mode}, {"include_unconfined", an.include_unconfined}},
                layer_inputs, at);
        }
      }
    }
    for (const auto& [mu, tracked] : tracked_by_friction) {
      if (tracked.size() < 2) continue;
      std::vector<std::size_t> inputs;
      for (const auto& [sigma, modes] : tracked) inputs.push_back(modes);
      NodeCoordinates at{"", seed, std::nan(""), std::nan(""), mu};
      b.add(StageKind::hertz_collapse, "collapse/" + s + "/mu=" + g(mu),
            {{"scaling", params::hertz_to_json(an.hertz)}, {"axis", axis_name(an.hertz_axis)}},
            inputs, at);
    }
  }
  return c;
}

}  // namespace gs::pipeline
