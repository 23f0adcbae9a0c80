#include "analysis/sound_speed.hpp"

#include <numbers>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

std::string_view to_string(DensityKind kind) {
  return kind == DensityKind::Grain ? "grain" : "packing";
}

Density Density::grain(double rho_grain) {
  detail::require_positive(rho_grain, "The grain density (kg/m³)");
  return {rho_grain, DensityKind::Grain};
}

Density Density::packing(double rho_grain, double packing_fraction) {
  detail::require_positive(rho_grain, "The grain density (kg/m³)");
  if (!(packing_fraction > 0.0 && packing_fraction < 1.0)) {
    throw InputError(msg("The packing fraction φ is ", packing_fraction,
                         "; a value strictly between 0 and 1 was expected."));
  }
  return {rho_grain * packing_fraction, DensityKind::Packing};
}

Density Density::packing_measured(double rho_packing) {
  detail::require_positive(rho_packing, "The packing density (kg/m³)");
  return {rho_packing, DensityKind::Packing};
}

SoundSpeed sound_speed(double omega, double height, StandingWave mode, const Density& density) {
  detail::require_positive(omega, "The resonance frequency ω (rad/s)");
  detail::require_positive(height, "The sample height l_y (m)");
  if (mode.quarter_wavelengths < 1) {
    throw InputError(msg("The standing wave has ", mode.quarter_wavelengths,
                         " quarter wavelengths over the sample height; at least 1 (λ/4) was "
                         "expected."));
  }
  SoundSpeed out;
  out.omega = omega;
  out.height = height;
  out.quarter_wavelengths = mode.quarter_wavelengths;
  out.wavelength = 4.0 * height / mode.quarter_wavelengths;
  out.speed = out.wavelength * omega / (2.0 * std::numbers::pi);
  out.density = density.value();
  out.density_kind = density.kind();
  out.modulus = out.density * out.speed * out.speed;
  return out;
}

}  // namespace gs::analysis
