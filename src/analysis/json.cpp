#include "analysis/json.hpp"

#include <cmath>
#include <concepts>

namespace gs::analysis {
namespace {

using nlohmann::json;

json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

template <class T>
json opt(const std::optional<T>& v) {
  if (!v) return nullptr;
  if constexpr (std::is_floating_point_v<T>) return num(*v);
  return json(*v);
}

json nums(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(num(x));
  return a;
}

/// Writes a scalar result's fields (analysis/fields.hpp) as one JSON object.
struct JsonWriter {
  json& out;
  void operator()(const char* key, double v) const { out[key] = num(v); }
  void operator()(const char* key, const std::optional<double>& v) const { out[key] = opt(v); }
  template <std::integral I>
  void operator()(const char* key, I v) const {
    out[key] = v;
  }
  void operator()(const char* key, const Choice& c) const { out[key] = c.text; }
  void operator()(const char*, const Harmonics& h) const {
    out["harmonic_amplitudes"] = nums(h.amplitudes);
    out["harmonic_phases"] = nums(h.phases);
  }
  template <ScalarResult T>
  void operator()(const char* key, const T& nested) const {
    json& inner = out[key] = json::object();
    fields(nested, JsonWriter{inner});
  }
};

}  // namespace

template <ScalarResult T>
void to_json(json& j, const T& result) {
  j = json::object();
  fields(result, JsonWriter{j});
}
template void to_json(json&, const SineFit&);
template void to_json(json&, const OscillationFit&);
template void to_json(json&, const CycleFit&);
template void to_json(json&, const ElasticModuli&);
template void to_json(json&, const PowerLawFit&);
template void to_json(json&, const SoundSpeed&);

void to_json(json& j, const Table& t) {
  j = json::array();
  for (std::size_t c = 0; c < t.cols(); ++c) {
    j.push_back({{"name", t.names()[c]}, {"values", nums(t.column(c))}});
  }
}

void to_json(json& j, const ModeShape& m) {
  j = {{"omega", num(m.omega)},
       {"y", nums(m.y)},
       {"mean_height", nums(m.mean_height)},
       {"amplitude", nums(m.amplitude)},
       {"phase", nums(m.phase)},
       {"signed_amplitude", nums(m.signed_amplitude)}};
}

void to_json(json& j, const Spectrum& s) {
  j = {{"omega", nums(s.omega)},
       {"local_strain", nums(s.local_strain)},
       {"phase", nums(s.phase)},
       {"drive_strain", nums(s.drive_strain)},
       {"transfer", nums(s.transfer)}};
  if (!s.coordination.empty()) j["coordination"] = nums(s.coordination);
  if (!s.slipping_ratio.empty()) j["slipping_ratio"] = nums(s.slipping_ratio);
  if (!s.kinetic_energy.empty()) j["kinetic_energy"] = nums(s.kinetic_energy);
}

void to_json(json& j, const Peak& p) {
  j = {{"omega", num(p.omega)},
       {"height", num(p.height)},
       {"omega_uncertainty", num(p.omega_uncertainty)},
       {"height_uncertainty", num(p.height_uncertainty)},
       {"prominence", num(p.prominence)},
       {"grid_index", p.grid_index},
       {"grid_omega", num(p.grid_omega)},
       {"grid_height", num(p.grid_height)},
       {"half_power_width", opt(p.half_power_width)},
       {"q_factor", opt(p.q_factor)},
       {"refined", p.refined},
       {"window_clipped", p.window_clipped},
       {"fit_points", p.fit_points},
       {"fit_residual_rms", num(p.fit_residual_rms)}};
}

void to_json(json& j, const PeakSearch& s) {
  j = {{"peaks", s.peaks},
       {"no_peak_reason", s.no_peak_reason.empty() ? json(nullptr) : json(s.no_peak_reason)},
       {"points_searched", s.points_searched},
       {"prominence_threshold", num(s.prominence_threshold)}};
}

void to_json(json& j, ModeFate f) {
  j = f == ModeFate::Continuing ? "continuing" : f == ModeFate::Merged ? "merged" : "vanished";
}

void to_json(json& j, const TrackedMode& m) {
  j = {{"id", m.id},
       {"steps", m.steps},
       {"drive_strain", nums(m.drive_strain)},
       {"omega", nums(m.omega)},
       {"peak_height", nums(m.peak_height)},
       {"fate", m.fate},
       {"merged_into", opt(m.merged_into)},
       {"end_step", opt(m.end_step)}};
}

void to_json(json& j, const ModeTracking& t) {
  j = {{"modes", t.modes}};
}

void to_json(json& j, const SofteningOnset& s) {
  j = {{"onset", opt(s.onset)},
       {"plateau_omega", num(s.plateau_omega)},
       {"threshold_omega", num(s.threshold_omega)},
       {"bracket_index", s.onset ? json(s.bracket_index) : json(nullptr)},
       {"note", s.note.empty() ? json(nullptr) : json(s.note)}};
}

void to_json(json& j, const ResonanceCurve& c) {
  j = {{"stress", num(c.stress)}, {"strain", nums(c.strain)}, {"omega", nums(c.omega)}};
}

void to_json(json& j, const HertzCollapse& h) {
  j = {{"spread_scaled", num(h.spread_scaled)},
       {"overlap_points_scaled", h.overlap_points_scaled},
       {"spread_unscaled", opt(h.spread_unscaled)},
       {"overlap_points_unscaled", h.overlap_points_unscaled},
       {"quality", opt(h.quality)},
       {"note", h.note.empty() ? json(nullptr) : json(h.note)},
       {"scaled", h.scaled},
       {"master_strain", nums(h.master_strain)},
       {"master_omega", nums(h.master_omega)},
       {"master_count", nums(h.master_count)}};
}

void to_json(json& j, CompressionRelation r) {
  j = std::string(to_string(r));
}

void to_json(json& j, ShearRelation r) {
  j = std::string(to_string(r));
}

void to_json(json& j, DensityKind k) {
  j = std::string(to_string(k));
}

}  // namespace gs::analysis
