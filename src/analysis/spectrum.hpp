#pragma once
// The spectrum of one frequency sweep: per-frequency results gathered into a table sorted by ω,
// with the transfer function ε_local/ε_drive.
//
// Paper, "Tests under compressional vibration" and "Slipping contact ratio and coordination
// number": ε_drive = A_drive/⟨l_y⟩; "we investigate the values of ε_local, ⟨Z_c⟩ and ⟨SCR⟩ in
// the same probing layer as a function of the driving frequency ω."

#include <optional>
#include <span>
#include <vector>

namespace gs::analysis {

/// One drive frequency of a sweep. The optional fields must be given for all points or none.
struct SweepPoint {
  double omega = 0.0;                    ///< rad/s
  double local_strain = 0.0;             ///< ε_local amplitude (from local_strain)
  double phase = 0.0;                    ///< φ, rad
  double drive_strain = 0.0;             ///< ε_drive = A_drive/⟨l_y⟩ at this frequency
  std::optional<double> coordination;    ///< ⟨Z_c⟩ over the last N' periods
  std::optional<double> slipping_ratio;  ///< ⟨SCR⟩ over the last N' periods (fraction)
  std::optional<double> kinetic_energy;  ///< ⟨E_kin⟩ of the probing layer, J
};

/// Columns sorted by increasing ω. Optional columns are empty when not given.
struct Spectrum {
  std::vector<double> omega;
  std::vector<double> local_strain;
  std::vector<double> phase;
  std::vector<double> drive_strain;
  std::vector<double> transfer;  ///< ε_local/ε_drive
  std::vector<double> coordination;
  std::vector<double> slipping_ratio;
  std::vector<double> kinetic_energy;
  std::size_t size() const { return omega.size(); }
};

/// Sorts the points by ω and forms transfer = ε_local/ε_drive. Throws gs::InputError for no
/// points, a non-finite value, ε_local < 0, ε_drive ≤ 0, ω ≤ 0, two points at the same ω, or an
/// optional field present on some points only.
Spectrum build_spectrum(std::span<const SweepPoint> points);

}  // namespace gs::analysis
