#pragma once
// The stored members of the scalar analysis results, each listed once: `fields(result, f)` calls
// f(name, value) per member in table-column order. The JSON form (analysis/json.cpp) and the
// one-row table form (analysis/columns.cpp) are both written from these lists, so that a member
// cannot appear in one form and not the other, or under two names.
//
// Values: a double, an optional<double> (empty: null in JSON, NaN in a table), an integer, a
// nested result (a JSON object; table columns prefixed "<name>_"), a Choice (an enumeration:
// its text in JSON, its code in a table) or Harmonics (SineFit's higher terms).
//
// `units_of(result)` lists the SI units of those of its members that have one, which its table
// columns carry (core/column_table.hpp) into the cache and the exported CSV headers; a member it
// does not list is dimensionless (a strain, a ratio, a count) or of a unit the result does not
// know (a fitted signal's amplitude).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/hertz_scaling.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/power_law.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/sound_speed.hpp"
#include "analysis/spectrum.hpp"
#include "core/field_list.hpp"

namespace gs::analysis {

/// A member's SI unit, as ColumnTable states units.
struct FieldUnit {
  std::string_view name, unit;
};
using FieldUnits = std::span<const FieldUnit>;

/// A result whose members are all dimensionless.
template <class T>
FieldUnits units_of(const T&) {
  return {};
}

/// An enumeration's value: `text` in JSON, `code` in a table.
struct Choice {
  std::string text;
  double code;
};

/// A fit's harmonics 1..H: JSON arrays harmonic_amplitudes and harmonic_phases; table columns
/// amplitude_k and phase_k (k = 1..H), interleaved.
struct Harmonics {
  const std::vector<double>& amplitudes;
  const std::vector<double>& phases;
};

template <class F>
void fields(const SineFit& s, F&& f) {
  GS_FIELDS(f, s, omega, amplitude, phase, offset, amplitude_stderr, phase_stderr, residual_rms,
            variance_explained, samples)
  f("harmonics", Harmonics{s.harmonic_amplitudes, s.harmonic_phases});
}

inline FieldUnits units_of(const SineFit&) {
  static constexpr FieldUnit u[] = {
      {"omega", "rad s-1"}, {"phase", "rad"}, {"phase_stderr", "rad"}};
  return u;
}

GS_DESCRIBE(OscillationFit, omega, mean, amplitude, phase, first_sample, samples_used, fit)
inline FieldUnits units_of(const OscillationFit&) {
  static constexpr FieldUnit u[] = {{"omega", "rad s-1"}, {"phase", "rad"}};
  return u;
}

GS_DESCRIBE(CycleFit, slope, intercept, slope_stderr, r_squared, slope_strain_rising,
            slope_strain_falling, loop_area, hysteresis_ratio, samples)
/// A cycle's stress against its strain: slopes, intercept and loop area (energy per volume) in Pa.
inline FieldUnits units_of(const CycleFit&) {
  static constexpr FieldUnit u[] = {{"slope", "Pa"},
                                    {"intercept", "Pa"},
                                    {"slope_stderr", "Pa"},
                                    {"slope_strain_rising", "Pa"},
                                    {"slope_strain_falling", "Pa"},
                                    {"loop_area", "Pa"}};
  return u;
}

template <class F>
void fields(const ElasticModuli& m, F&& f) {
  f("relation", Choice{std::string(to_string(m.relation)),
                       m.relation == CompressionRelation::PaperAsWritten ? 0.0 : 1.0});
  f("shear_relation", Choice{std::string(to_string(m.shear_relation)),
                             m.shear_relation == ShearRelation::PaperAsWritten ? 0.0 : 1.0});
  GS_FIELDS(f, m, young, poisson, bulk, shear_modulus, compression, shear)
}
inline FieldUnits units_of(const ElasticModuli&) {
  static constexpr FieldUnit u[] = {{"young", "Pa"}, {"bulk", "Pa"}, {"shear_modulus", "Pa"}};
  return u;
}

GS_DESCRIBE(PowerLawFit, exponent, prefactor, exponent_stderr, confidence, exponent_low,
            exponent_high, r_squared, samples)

template <class F>
void fields(const SoundSpeed& s, F&& f) {
  GS_FIELDS(f, s, omega, height, quarter_wavelengths, wavelength, speed, density)
  f("density_kind", Choice{std::string(to_string(s.density_kind)),
                           s.density_kind == DensityKind::Grain ? 0.0 : 1.0});
  f("modulus", s.modulus);
}
inline FieldUnits units_of(const SoundSpeed&) {
  static constexpr FieldUnit u[] = {{"omega", "rad s-1"},  {"height", "m"},
                                    {"wavelength", "m"},   {"speed", "m s-1"},
                                    {"density", "kg m-3"}, {"modulus", "Pa"}};
  return u;
}

GS_DESCRIBE(Peak, omega, height, omega_uncertainty, height_uncertainty, prominence, grid_index,
            grid_omega, grid_height, half_power_width, q_factor, refined, window_clipped,
            fit_points, fit_residual_rms)
inline FieldUnits units_of(const Peak&) {
  static constexpr FieldUnit u[] = {{"omega", "rad s-1"},
                                    {"omega_uncertainty", "rad s-1"},
                                    {"grid_omega", "rad s-1"},
                                    {"half_power_width", "rad s-1"}};
  return u;
}

template <class T>
concept ScalarResult = requires(const T& x) {
  fields(x, [](const char*, const auto&) {});
};

// The series results' columns, each listed once for their JSON arrays and table columns alike:
// `columns(result, f)` calls f(name, values) per column in table order.

/// A column written only when it holds values (the optional per-point observables).
struct IfAny {
  const std::vector<double>& values;
};

template <class F>
void columns(const ModeShape& m, F&& f) {
  GS_FIELDS(f, m, y, mean_height, amplitude, phase, signed_amplitude)
}
inline FieldUnits units_of(const ModeShape&) {
  static constexpr FieldUnit u[] = {{"y", "m"}, {"mean_height", "m"}, {"phase", "rad"}};
  return u;
}

template <class F>
void columns(const Spectrum& s, F&& f) {
  GS_FIELDS(f, s, omega, local_strain, phase, drive_strain, transfer)
  auto if_any = [&f](const char* name, const std::vector<double>& v) { f(name, IfAny{v}); };
  GS_FIELDS(if_any, s, coordination, slipping_ratio, kinetic_energy)
}
inline FieldUnits units_of(const Spectrum&) {
  static constexpr FieldUnit u[] = {
      {"omega", "rad s-1"}, {"phase", "rad"}, {"kinetic_energy", "J"}};
  return u;
}

template <class F>
void columns(const HertzCollapse& h, F&& f) {
  GS_FIELDS(f, h, master_strain, master_omega, master_count)
}
inline FieldUnits units_of(const HertzCollapse&) {
  static constexpr FieldUnit u[] = {{"master_omega", "rad s-1"}};
  return u;
}

/// The unit `units` gives member `name`, or "".
inline std::string unit_of(FieldUnits units, std::string_view name) {
  for (const FieldUnit& u : units)
    if (u.name == name) return std::string(u.unit);
  return {};
}

}  // namespace gs::analysis
