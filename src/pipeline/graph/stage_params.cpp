#include "pipeline/graph/stage_params.hpp"

#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "core/field_list.hpp"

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

GS_DESCRIBE(dem::StepSettings, dt, skin, gravity, overlap_limit)
GS_DESCRIBE(protocols::ServoSettings, max_speed, gain_p, gain_i)
GS_DESCRIBE(protocols::EquilibriumCriterion, enabled, stress_tolerance, kinetic_ratio,
            height_tolerance, window, check_interval, consecutive, min_duration)
GS_DESCRIBE(protocols::PackingParams, count, radius_small, radius_large, mass_fraction_small, lx,
            lz, height, seed, material, settings)
GS_DESCRIBE(protocols::CompactionParams, stress, duration, servo, criterion)
GS_DESCRIBE(protocols::PerturbationParams, stress, duration, omega, relative_amplitude, servo,
            criterion)
GS_DESCRIBE(protocols::RelaxationParams, stress, duration, servo, criterion)
GS_DESCRIBE(Preparation, compaction, perturbation, relaxation)
GS_DESCRIBE(protocols::CycleParams, paper_rate, lid_speed, leg_time, strain_amplitude,
            transit_times, samples_per_leg, servo)
GS_DESCRIBE(protocols::RefinementSettings, enabled, tolerance, factor, max_levels, half_width,
            min_relative_prominence, fit_level, fit_half_window, min_fit_points)
GS_DESCRIBE(protocols::ProbeLayout, layer_bottom, layer_top, section_thickness, slabs)
GS_DESCRIBE(protocols::PeriodServoSettings, gain_p, gain_i, max_speed)

template <class F>
void fields(protocols::BoundarySettings& b, F&& f) {
  f("kind", Named<protocols::BottomBoundary>{b.kind, boundary_name,
                                             protocols::bottom_boundary_from_string});
  f("period_servo", b.period_servo);
  f("reference_servo", b.reference);
  GS_FIELDS(f, b, settle_periods, repeat_unconfined)
}

GS_DESCRIBE(protocols::SteadyStateEnd, enabled, window_periods, min_periods, tolerance)

/// The sweep's step parameters and plan in one flat object; the refinement is added apart
/// (only when it is on, so that a fixed plan's key does not depend on refinement settings).
template <class F>
void fields(Sweep& s, F&& f) {
  protocols::AcStepParams& p = s.step;
  GS_FIELDS(f, p, stress, amplitude, periods, averaging_periods, samples_per_period, probe,
            boundary, confinement_tolerance, steady_state)
  GS_FIELDS(f, s, omegas, friction, dt)
  f("series", Named<SeriesStorage>{s.series, series_name, series_parse});
}

template <class F>
void fields(analysis::PeakOptions& p, F&& f) {
  GS_FIELDS(f, p, min_prominence, min_relative_prominence, fit_level, fit_half_window, omega_min)
  f("omega_max", Bound{p.omega_max});
  f("power_spectrum", p.power_spectrum);
}

GS_DESCRIBE(analysis::HertzScalingOptions, omega_exponent, strain_exponent, reference_stress,
            master_points, min_overlap_points)
GS_DESCRIBE(analysis::SofteningOptions, drop_fraction, plateau_points, log_interpolation)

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

// The parameter sets whose JSON form is their field list, as it is.
#define GS_PARAMS_JSON(name, Type)       \
  Json name##_to_json(const Type& x) {   \
    return encode(x);                    \
  }                                      \
  Type name##_from_json(const Json& j) { \
    return read<Type>(j);                \
  }

GS_PARAMS_JSON(packing, protocols::PackingParams)
GS_PARAMS_JSON(preparation, Preparation)
GS_PARAMS_JSON(cycle, protocols::CycleParams)
GS_PARAMS_JSON(peaks, analysis::PeakOptions)
GS_PARAMS_JSON(hertz, analysis::HertzScalingOptions)
GS_PARAMS_JSON(softening, analysis::SofteningOptions)

Json refinement_to_json(const protocols::RefinementSettings& r) {
  Json j = encode(r);
  j["rule"] = protocols::kRefinementRule;  // written for the key, never read back
  // Only when on, so that the keys of sweeps refined without it stay what they were.
  if (r.onset) j["onset"] = true;
  return j;
}
protocols::RefinementSettings refinement_from_json(const Json& j) {
  protocols::RefinementSettings r = read<protocols::RefinementSettings>(j);
  r.onset = j.value("onset", false);
  return r;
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

}  // namespace gs::pipeline::params
