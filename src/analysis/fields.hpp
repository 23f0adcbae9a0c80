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

#include "analysis/local_strain.hpp"
#include "analysis/moduli.hpp"
#include "analysis/power_law.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/sound_speed.hpp"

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
  f("omega", s.omega);
  f("amplitude", s.amplitude);
  f("phase", s.phase);
  f("offset", s.offset);
  f("amplitude_stderr", s.amplitude_stderr);
  f("phase_stderr", s.phase_stderr);
  f("residual_rms", s.residual_rms);
  f("variance_explained", s.variance_explained);
  f("samples", s.samples);
  f("harmonics", Harmonics{s.harmonic_amplitudes, s.harmonic_phases});
}

template <class F>
void fields(const OscillationFit& o, F&& f) {
  f("omega", o.omega);
  f("mean", o.mean);
  f("amplitude", o.amplitude);
  f("phase", o.phase);
  f("first_sample", o.first_sample);
  f("samples_used", o.samples_used);
  f("fit", o.fit);
}

template <class F>
void fields(const CycleFit& c, F&& f) {
  f("slope", c.slope);
  f("intercept", c.intercept);
  f("slope_stderr", c.slope_stderr);
  f("r_squared", c.r_squared);
  f("slope_strain_rising", c.slope_strain_rising);
  f("slope_strain_falling", c.slope_strain_falling);
  f("loop_area", c.loop_area);
  f("hysteresis_ratio", c.hysteresis_ratio);
  f("samples", c.samples);
}

template <class F>
void fields(const ElasticModuli& m, F&& f) {
  f("relation", Choice{std::string(to_string(m.relation)),
                       m.relation == CompressionRelation::PaperAsWritten ? 0.0 : 1.0});
  f("shear_relation", Choice{std::string(to_string(m.shear_relation)),
                             m.shear_relation == ShearRelation::PaperAsWritten ? 0.0 : 1.0});
  f("young", m.young);
  f("poisson", m.poisson);
  f("bulk", m.bulk);
  f("shear_modulus", m.shear_modulus);
  f("compression", m.compression);
  f("shear", m.shear);
}

template <class F>
void fields(const PowerLawFit& p, F&& f) {
  f("exponent", p.exponent);
  f("prefactor", p.prefactor);
  f("exponent_stderr", p.exponent_stderr);
  f("confidence", p.confidence);
  f("exponent_low", p.exponent_low);
  f("exponent_high", p.exponent_high);
  f("r_squared", p.r_squared);
  f("samples", p.samples);
}

template <class F>
void fields(const SoundSpeed& s, F&& f) {
  f("omega", s.omega);
  f("height", s.height);
  f("quarter_wavelengths", s.quarter_wavelengths);
  f("wavelength", s.wavelength);
  f("speed", s.speed);
  f("density", s.density);
  f("density_kind", Choice{std::string(to_string(s.density_kind)),
                           s.density_kind == DensityKind::Grain ? 0.0 : 1.0});
  f("modulus", s.modulus);
}

template <class T>
concept ScalarResult = requires(const T& x) {
  fields(x, [](const char*, const auto&) {});
};

}  // namespace gs::analysis
