#pragma once
// Sound speed and modulus from a resonance frequency and its standing-wave shape.
//
// Paper, "Resonance, Hertzian scaling and softening": "we measure a resonant frequency
// ω ∼ 1.5·10^5 rad/s with a wavelength λ = 2 l_y which gives a longitudinal sound speed
// c = λω/2π = 500 m/s. The bulk modulus can then be deduced by K = ρc² ∼ 625 MPa". The low-stress
// samples show λ/4 and 3λ/4 modes (free top, clamped bottom), the high-stress one λ/2.
// Two cautions the paper's text blurs: (1) 625 MPa = 2500 kg/m³ × (500 m/s)², i.e. the grain
// density, whereas a wave in the packing travels with the packing density φρ_grain (≈ 1400–1550
// kg/m³); (2) ρc² of a longitudinal wave in uniaxial strain is K + 4G/3, not K. Hence the density
// kind is a required, explicit argument and the result is called a modulus M, not K.

#include <string_view>

namespace gs::analysis {

/// Sample height l_y = q·λ/4: q = 1 for λ/4, 2 for λ/2, 3 for 3λ/4, ...
struct StandingWave {
  int quarter_wavelengths = 0;
  static constexpr StandingWave quarter() { return {1}; }
  static constexpr StandingWave half() { return {2}; }
  static constexpr StandingWave three_quarters() { return {3}; }
  static constexpr StandingWave full() { return {4}; }
};

enum class DensityKind { Grain, Packing };

std::string_view to_string(DensityKind kind);

/// A density whose meaning is stated at construction; there is deliberately no default.
class Density {
 public:
  static Density grain(double rho_grain);
  /// φ·ρ_grain, the mass per unit volume of the packing.
  static Density packing(double rho_grain, double packing_fraction);
  /// A measured packing density (sample mass / sample volume).
  static Density packing_measured(double rho_packing);
  double value() const { return value_; }
  DensityKind kind() const { return kind_; }

 private:
  Density(double value, DensityKind kind) : value_(value), kind_(kind) {}
  double value_;
  DensityKind kind_;
};

struct SoundSpeed {
  double omega = 0.0;   ///< rad/s
  double height = 0.0;  ///< l_y, m
  int quarter_wavelengths = 0;
  double wavelength = 0.0;  ///< λ = 4 l_y / q, m
  double speed = 0.0;       ///< c = λω/(2π), m/s
  double density = 0.0;     ///< ρ used, kg/m³
  DensityKind density_kind = DensityKind::Packing;
  double modulus = 0.0;  ///< M = ρc², Pa (longitudinal: K + 4G/3 in uniaxial strain)
};

/// c = λω/(2π) with λ = 4 l_y/q, and M = ρc². Throws gs::InputError for non-positive or
/// non-finite ω, l_y or q.
SoundSpeed sound_speed(double omega, double height, StandingWave mode, const Density& density);

}  // namespace gs::analysis
