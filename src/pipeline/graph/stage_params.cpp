#include "pipeline/graph/stage_params.hpp"

#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace gs::pipeline::params {

namespace {

// Each parameter struct's stored members are listed once, in a `fields` overload; the writer and
// the reader both walk that list, so a member cannot be written under one name and read under
// another, or written and never read. The names are the cache keys' bytes: renaming one changes
// every key that holds it.

/// A limit that may be infinite; JSON has no infinity, so an unbounded limit is stored as null.
struct Bound {
  double& value;
};

/// An enumeration stored by its name.
template <class E>
struct Named {
  E& value;
  const char* (*name)(E);
  E (*parse)(const std::string&);
};

const char* series_name(SeriesStorage s) {
  return s == SeriesStorage::window ? "window" : "full";
}
SeriesStorage series_parse(const std::string& name) {
  return name == "full" ? SeriesStorage::full : SeriesStorage::window;
}
const char* boundary_name(protocols::BottomBoundary b) {
  return protocols::to_string(b);
}

template <class F>
void fields(dem::Material& m, F&& f) {
  dem::material_fields(m, f);
}

template <class F>
void fields(dem::StepSettings& s, F&& f) {
  f("dt", s.dt);
  f("skin", s.skin);
  f("gravity", s.gravity);
  f("overlap_limit", s.overlap_limit);
}

template <class F>
void fields(protocols::ServoSettings& s, F&& f) {
  f("max_speed", s.max_speed);
  f("gain_p", s.gain_p);
  f("gain_i", s.gain_i);
}

template <class F>
void fields(protocols::EquilibriumCriterion& c, F&& f) {
  f("enabled", c.enabled);
  f("stress_tolerance", c.stress_tolerance);
  f("kinetic_ratio", c.kinetic_ratio);
  f("height_tolerance", c.height_tolerance);
  f("window", c.window);
  f("check_interval", c.check_interval);
  f("consecutive", c.consecutive);
  f("min_duration", c.min_duration);
}

template <class F>
void fields(protocols::PackingParams& p, F&& f) {
  f("count", p.count);
  f("radius_small", p.radius_small);
  f("radius_large", p.radius_large);
  f("mass_fraction_small", p.mass_fraction_small);
  f("lx", p.lx);
  f("lz", p.lz);
  f("height", p.height);
  f("seed", p.seed);
  f("material", p.material);
  f("settings", p.settings);
}

template <class F>
void fields(protocols::CompactionParams& c, F&& f) {
  f("stress", c.stress);
  f("duration", c.duration);
  f("servo", c.servo);
  f("criterion", c.criterion);
}

template <class F>
void fields(protocols::PerturbationParams& p, F&& f) {
  f("stress", p.stress);
  f("duration", p.duration);
  f("omega", p.omega);
  f("relative_amplitude", p.relative_amplitude);
  f("servo", p.servo);
  f("criterion", p.criterion);
}

template <class F>
void fields(protocols::RelaxationParams& r, F&& f) {
  f("stress", r.stress);
  f("duration", r.duration);
  f("servo", r.servo);
  f("criterion", r.criterion);
}

template <class F>
void fields(Preparation& p, F&& f) {
  f("compaction", p.compaction);
  f("perturbation", p.perturbation);
  f("relaxation", p.relaxation);
}

template <class F>
void fields(protocols::CycleParams& p, F&& f) {
  f("paper_rate", p.paper_rate);
  f("lid_speed", p.lid_speed);
  f("leg_time", p.leg_time);
  f("strain_amplitude", p.strain_amplitude);
  f("transit_times", p.transit_times);
  f("samples_per_leg", p.samples_per_leg);
  f("servo", p.servo);
}

template <class F>
void fields(protocols::RefinementSettings& r, F&& f) {
  f("enabled", r.enabled);
  f("tolerance", r.tolerance);
  f("factor", r.factor);
  f("max_levels", r.max_levels);
  f("half_width", r.half_width);
  f("min_relative_prominence", r.min_relative_prominence);
  f("fit_level", r.fit_level);
  f("fit_half_window", r.fit_half_window);
  f("min_fit_points", r.min_fit_points);
}

template <class F>
void fields(protocols::ProbeLayout& p, F&& f) {
  f("layer_bottom", p.layer_bottom);
  f("layer_top", p.layer_top);
  f("section_thickness", p.section_thickness);
  f("slabs", p.slabs);
}

template <class F>
void fields(protocols::PeriodServoSettings& s, F&& f) {
  f("gain_p", s.gain_p);
  f("gain_i", s.gain_i);
  f("max_speed", s.max_speed);
}

template <class F>
void fields(protocols::BoundarySettings& b, F&& f) {
  f("kind", Named<protocols::BottomBoundary>{b.kind, boundary_name,
                                             protocols::bottom_boundary_from_string});
  f("period_servo", b.period_servo);
  f("reference_servo", b.reference);
  f("settle_periods", b.settle_periods);
  f("repeat_unconfined", b.repeat_unconfined);
}

template <class F>
void fields(protocols::SteadyStateEnd& e, F&& f) {
  f("enabled", e.enabled);
  f("window_periods", e.window_periods);
  f("min_periods", e.min_periods);
  f("tolerance", e.tolerance);
}

/// The sweep's step parameters and plan in one flat object; the refinement is added apart
/// (only when it is on, so that a fixed plan's key does not depend on refinement settings).
template <class F>
void fields(Sweep& s, F&& f) {
  protocols::AcStepParams& p = s.step;
  f("stress", p.stress);
  f("amplitude", p.amplitude);
  f("periods", p.periods);
  f("averaging_periods", p.averaging_periods);
  f("samples_per_period", p.samples_per_period);
  f("probe", p.probe);
  f("boundary", p.boundary);
  f("confinement_tolerance", p.confinement_tolerance);
  f("steady_state", p.steady_state);
  f("omegas", s.omegas);
  f("friction", s.friction);
  f("dt", s.dt);
  f("series", Named<SeriesStorage>{s.series, series_name, series_parse});
}

template <class F>
void fields(analysis::PeakOptions& p, F&& f) {
  f("min_prominence", p.min_prominence);
  f("min_relative_prominence", p.min_relative_prominence);
  f("fit_level", p.fit_level);
  f("fit_half_window", p.fit_half_window);
  f("omega_min", p.omega_min);
  f("omega_max", Bound{p.omega_max});
  f("power_spectrum", p.power_spectrum);
}

template <class F>
void fields(analysis::HertzScalingOptions& h, F&& f) {
  f("omega_exponent", h.omega_exponent);
  f("strain_exponent", h.strain_exponent);
  f("reference_stress", h.reference_stress);
  f("master_points", h.master_points);
  f("min_overlap_points", h.min_overlap_points);
}

template <class F>
void fields(analysis::SofteningOptions& s, F&& f) {
  f("drop_fraction", s.drop_fraction);
  f("plateau_points", s.plateau_points);
  f("log_interpolation", s.log_interpolation);
}

template <class T>
concept Described = requires(T& x) {
  fields(x, [](const char*, auto&&) {});
};

template <class T>
Json encode(const T& x);

template <class T>
void decode(const Json& j, T& x);

struct Writer {
  Json& out;
  template <class T>
  void operator()(const char* key, T&& member) const {
    out[key] = encode(member);
  }
};

struct Reader {
  const Json& in;
  template <class T>
  void operator()(const char* key, T&& member) const {
    decode(in.at(key), member);
  }
};

template <class T>
Json encode(const T& x) {
  if constexpr (Described<T>) {
    Json j = Json::object();
    fields(const_cast<T&>(x), Writer{j});  // the writer only reads the members
    return j;
  } else if constexpr (std::is_same_v<T, Vec3>) {
    return Json::array({x.x(), x.y(), x.z()});
  } else if constexpr (std::is_same_v<T, Bound>) {
    return std::isinf(x.value) ? Json() : Json(x.value);
  } else if constexpr (requires { x.name(x.value); }) {
    return x.name(x.value);
  } else {
    return Json(x);
  }
}

template <class T>
void decode(const Json& j, T& x) {
  if constexpr (Described<T>) {
    fields(x, Reader{j});
  } else if constexpr (std::is_same_v<T, Vec3>) {
    x = Vec3(j.at(0).get<Real>(), j.at(1).get<Real>(), j.at(2).get<Real>());
  } else if constexpr (std::is_same_v<T, Bound>) {
    x.value = j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
  } else if constexpr (requires { x.parse(std::string()); }) {
    x.value = x.parse(j.get<std::string>());
  } else {
    x = j.get<T>();
  }
}

template <class T>
T read(const Json& j) {
  T x;
  decode(j, x);
  return x;
}

}  // namespace

Json packing_to_json(const protocols::PackingParams& p) {
  return encode(p);
}
protocols::PackingParams packing_from_json(const Json& j) {
  return read<protocols::PackingParams>(j);
}

Json preparation_to_json(const Preparation& p) {
  return encode(p);
}
Preparation preparation_from_json(const Json& j) {
  return read<Preparation>(j);
}

Json cycle_to_json(const protocols::CycleParams& p) {
  return encode(p);
}
protocols::CycleParams cycle_from_json(const Json& j) {
  return read<protocols::CycleParams>(j);
}

Json refinement_to_json(const protocols::RefinementSettings& r) {
  Json j = encode(r);
  j["rule"] = protocols::kRefinementRule;  // written for the key, never read back
  return j;
}
protocols::RefinementSettings refinement_from_json(const Json& j) {
  return read<protocols::RefinementSettings>(j);
}

Json sweep_to_json(const Sweep& s) {
  Json j = encode(s);
  if (s.refinement.enabled) j["refinement"] = refinement_to_json(s.refinement);
  return j;
}
Sweep sweep_from_json(const Json& j) {
  Sweep s = read<Sweep>(j);
  if (j.contains("refinement")) s.refinement = refinement_from_json(j.at("refinement"));
  return s;
}

Json peaks_to_json(const analysis::PeakOptions& p) {
  return encode(p);
}
analysis::PeakOptions peaks_from_json(const Json& j) {
  return read<analysis::PeakOptions>(j);
}

Json hertz_to_json(const analysis::HertzScalingOptions& h) {
  return encode(h);
}
analysis::HertzScalingOptions hertz_from_json(const Json& j) {
  return read<analysis::HertzScalingOptions>(j);
}

Json softening_to_json(const analysis::SofteningOptions& s) {
  return encode(s);
}
analysis::SofteningOptions softening_from_json(const Json& j) {
  return read<analysis::SofteningOptions>(j);
}

}  // namespace gs::pipeline::params
