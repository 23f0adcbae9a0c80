#pragma once
// The stored members of the scalar analysis results, each listed once: `fields(result, f)` calls
// f(name, value) per member in table-column order. The JSON form (analysis/json.cpp) and the
// one-row table form (analysis/columns.cpp) are both written from these lists, so that a member
// cannot appear in one form and not the other, or under two names.
//
// Values: a double, an optional<double> (empty: null in JSON, NaN in a table), an integer, a
// nested result (a JSON object; table columns prefixed "<name>_"), a Choice (an enumeration:
// its text in JSON, its code in a table) or Harmonics (SineFit's higher terms).

#include <optional>
#include <string>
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

GS_DESCRIBE(OscillationFit, omega, mean, amplitude, phase, first_sample, samples_used, fit)
GS_DESCRIBE(CycleFit, slope, intercept, slope_stderr, r_squared, slope_strain_rising,
            slope_strain_falling, loop_area, hysteresis_ratio, samples)

template <class F>
void fields(const ElasticModuli& m, F&& f) {
  f("relation", Choice{std::string(to_string(m.relation)),
                       m.relation == CompressionRelation::PaperAsWritten ? 0.0 : 1.0});
  f("shear_relation", Choice{std::string(to_string(m.shear_relation)),
                             m.shear_relation == ShearRelation::PaperAsWritten ? 0.0 : 1.0});
  GS_FIELDS(f, m, young, poisson, bulk, shear_modulus, compression, shear)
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

GS_DESCRIBE(Peak, omega, height, omega_uncertainty, height_uncertainty, prominence, grid_index,
            grid_omega, grid_height, half_power_width, q_factor, refined, window_clipped,
            fit_points, fit_residual_rms)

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

template <class F>
void columns(const Spectrum& s, F&& f) {
  GS_FIELDS(f, s, omega, local_strain, phase, drive_strain, transfer)
  auto if_any = [&f](const char* name, const std::vector<double>& v) { f(name, IfAny{v}); };
  GS_FIELDS(if_any, s, coordination, slipping_ratio, kinetic_energy)
}

template <class F>
void columns(const HertzCollapse& h, F&& f) {
  GS_FIELDS(f, h, master_strain, master_omega, master_count)
}

}  // namespace gs::analysis
