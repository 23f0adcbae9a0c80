#include "pipeline/stages/resonance_modulus.hpp"

#include <cmath>
#include <limits>

#include "analysis/sound_speed.hpp"
#include "core/error.hpp"

namespace gs::pipeline {

using Json = nlohmann::json;

Artifact resonance_modulus(const NodeSpec& node, const std::vector<Artifact>& in) {
  const Artifact& modes = in.at(0);
  const Artifact& sample = in.at(1);
  const double rho_grain = node.params.at("density_grain");
  const int quarters = node.params.at("quarter_wavelengths");
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Artifact a;
  a.summary = {{"stress", modes.summary.at("stress")},
               {"friction", modes.summary.at("friction")},
               {"quarter_wavelengths", quarters}};
  // The first resonance at the lowest drive amplitude: the linear regime.
  double omega = kNaN, strain = kNaN;
  if (modes.has_table("modes")) {
    const ColumnTable& t = modes.table("modes");
    const auto& id = t.column("mode_id");
    const auto& drive = t.column("drive_strain");
    for (std::size_t r = 0; r < id.size(); ++r)
      if (id[r] == 0 && (std::isnan(strain) || drive[r] < strain)) {
        strain = drive[r];
        omega = t.column("omega")[r];
      }
  }
  if (std::isnan(omega)) {
    a.summary["available"] = false;
    a.summary["reason"] = "no first mode was tracked at this stress";
    return a;
  }
  const Json& record = sample.summary.at("sample");
  const double height = record.at("height_m");
  const double phi = record.at("packing_fraction");
  const analysis::StandingWave wave{quarters};
  const analysis::SoundSpeed grain =
      analysis::sound_speed(omega, height, wave, analysis::Density::grain(rho_grain));
  const analysis::SoundSpeed packing =
      analysis::sound_speed(omega, height, wave, analysis::Density::packing(rho_grain, phi));
  // The compression cycle's slope is the P-wave modulus M = K + 4G/3 in uniaxial strain.
  double cycles_m = kNaN, cycles_k = kNaN;
  if (in.size() > 2 && in[2].summary.value("available", false)) {
    const ColumnTable& t = in[2].table("moduli");
    cycles_m = t.column("compression_slope").at(0);
    cycles_k = t.column("bulk").at(0);
  }
  a.summary["available"] = true;
  a.add_table(
      "resonance_modulus",
      {{"stress", "omega", "drive_strain", "height", "wavelength", "speed", "density_grain",
        "modulus_grain_density", "density_packing", "modulus_packing_density",
        "cycles_p_wave_modulus", "cycles_bulk_modulus", "packing_over_cycles"},
       {"Pa", "rad s-1", "", "m", "m", "m s-1", "kg m-3", "Pa", "kg m-3", "Pa", "Pa", "Pa", ""},
       {{modes.summary.at("stress").get<double>()},
        {omega},
        {strain},
        {height},
        {grain.wavelength},
        {grain.speed},
        {grain.density},
        {grain.modulus},
        {packing.density},
        {packing.modulus},
        {cycles_m},
        {cycles_k},
        {packing.modulus / cycles_m}}});
  return a;
}

}  // namespace gs::pipeline
