#pragma once
// Onset of resonance-frequency softening along a tracked mode.
//
// Paper, "Resonance, Hertzian scaling and softening" and Fig. 4: "Resonant frequency remains
// constant for low drive strain, then decreases above a threshold value." and "Samples at high
// loading stress ... show a clear linear regime at low local strain ε_local followed by a
// softening."

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "analysis/mode_tracking.hpp"

namespace gs::analysis {

struct SofteningOptions {
  double drop_fraction = 0.01;     ///< onset when ω ≤ (1 − drop_fraction)·ω_plateau
  std::size_t plateau_points = 3;  ///< the first points, averaged, define ω_plateau
  bool log_interpolation = true;   ///< interpolate in log x (amplitude series are log-spaced)
};

struct SofteningOnset {
  std::optional<double> onset;    ///< x at the threshold crossing; empty if ω never drops so far
  double plateau_omega = 0.0;     ///< mean ω of the plateau points, rad/s
  double threshold_omega = 0.0;   ///< (1 − drop_fraction)·plateau_omega
  std::size_t bracket_index = 0;  ///< first point below threshold (valid when onset is set)
  std::string note;               ///< why there is no onset, when there is none
};

/// x is the drive or local strain, ω the tracked resonance frequency, in order of increasing
/// drive. The onset is the first crossing of ω_thr = (1 − f)·ω_plateau, interpolated linearly
/// between the bracketing points in ln x (or x): x* with ω(x*) = ω_thr. x need not be monotonic
/// (ε_local at resonance may saturate); points are taken in the order given. Throws
/// gs::InputError for mismatched, non-finite or non-positive inputs, f outside (0, 1), fewer than
/// plateau_points + 1 points, or a plateau point already below ω_thr (no flat plateau).
SofteningOnset softening_onset(std::span<const double> x, std::span<const double> omega,
                               const SofteningOptions& options = {});

enum class StrainAxis { DriveStrain, LocalStrain };

/// softening_onset on a tracked mode, against its drive strain or its ε_local at resonance.
SofteningOnset softening_onset(const TrackedMode& mode, StrainAxis axis,
                               const SofteningOptions& options = {});

}  // namespace gs::analysis
