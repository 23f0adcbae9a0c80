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

/// Writes a series result's columns (analysis/fields.hpp) as JSON arrays.
struct ColumnWriter {
  json& out;
  void operator()(const char* key, const std::vector<double>& v) const { out[key] = nums(v); }
  void operator()(const char* key, const IfAny& v) const {
    if (!v.values.empty()) out[key] = nums(v.values);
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
template void to_json(json&, const Peak&);

void to_json(json& j, const ModeShape& m) {
  j = {{"omega", num(m.omega)}};
  columns(m, ColumnWriter{j});
}

void to_json(json& j, const Spectrum& s) {
  j = json::object();
  columns(s, ColumnWriter{j});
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
       {"scaled", h.scaled}};
  columns(h, ColumnWriter{j});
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
