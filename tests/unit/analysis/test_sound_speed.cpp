#include <gtest/gtest.h>

#include "analysis/sound_speed.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::kPi;

TEST(SoundSpeed, PaperHalfWavelengthExample) {
  // ω = 1.5e5 rad/s, λ = 2 l_y with l_y = 1.2 cm: c = 0.024 · 1.5e5 / 2π = 572.96 m/s
  // (the paper rounds to "500 m/s").
  const SoundSpeed s = sound_speed(1.5e5, 1.2e-2, StandingWave::half(), Density::grain(2500));
  EXPECT_DOUBLE_EQ(s.wavelength, 0.024);
  EXPECT_NEAR(s.speed, 3600.0 / (2 * kPi), 1e-9);
  EXPECT_NEAR(s.modulus, 2500.0 * s.speed * s.speed, 1e-3);
  EXPECT_EQ(s.density_kind, DensityKind::Grain);
}

TEST(SoundSpeed, ThePapersSixHundredTwentyFiveMegapascalsUseTheGrainDensity) {
  // K = ρc² ∼ 625 MPa with c = 500 m/s holds for ρ = 2500 kg/m³ (grains), not for the packing
  // (φ ≈ 0.61 → 1525 kg/m³, giving 381 MPa). Feed ω so that c = 500 m/s exactly.
  const double ly = 1.2e-2, w = 500.0 * 2 * kPi / (2 * ly);
  EXPECT_NEAR(sound_speed(w, ly, StandingWave::half(), Density::grain(2500)).modulus, 625e6, 1e-3);
  const SoundSpeed p = sound_speed(w, ly, StandingWave::half(), Density::packing(2500, 0.61));
  EXPECT_NEAR(p.density, 1525.0, 1e-9);
  EXPECT_NEAR(p.modulus, 1525.0 * 250000.0, 1e-3);
  EXPECT_EQ(p.density_kind, DensityKind::Packing);
}

TEST(SoundSpeed, ModeShapesSetTheWavelength) {
  const double ly = 1e-2, w = 1e5;
  EXPECT_DOUBLE_EQ(sound_speed(w, ly, StandingWave::quarter(), Density::grain(1)).wavelength, 4e-2);
  EXPECT_DOUBLE_EQ(sound_speed(w, ly, StandingWave::three_quarters(), Density::grain(1)).wavelength,
                   4e-2 / 3);
  EXPECT_DOUBLE_EQ(sound_speed(w, ly, StandingWave::full(), Density::grain(1)).wavelength, 1e-2);
  EXPECT_DOUBLE_EQ(sound_speed(w, ly, StandingWave{6}, Density::grain(1)).wavelength, 4e-2 / 6);
}

TEST(SoundSpeed, RejectsBadInput) {
  EXPECT_THROW(sound_speed(0, 1e-2, StandingWave::half(), Density::grain(2500)), InputError);
  EXPECT_THROW(sound_speed(1e5, -1, StandingWave::half(), Density::grain(2500)), InputError);
  EXPECT_THROW(sound_speed(1e5, 1e-2, StandingWave{0}, Density::grain(2500)), InputError);
  EXPECT_THROW(Density::grain(0), InputError);
  EXPECT_THROW(Density::packing(2500, 1.2), InputError);
  EXPECT_THROW(Density::packing_measured(-3), InputError);
}

}  // namespace
}  // namespace gs::analysis
