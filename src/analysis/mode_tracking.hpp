#pragma once
// Following resonance modes from low to high drive amplitude.
//
// Paper, "Resonance, Hertzian scaling and softening": "As the drive strain increases, resonance
// frequencies decrease and resonant peaks broaden and start to merge with each other." and
// "the two first modes at low loading stress merge as drive strain increases and, at high
// loading stress and high drive strain, only the first mode remains."

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "analysis/peaks.hpp"

namespace gs::analysis {

/// The peaks found in the sweep at one drive amplitude.
struct AmplitudeStep {
  double drive_strain = 0.0;  ///< ε_drive of the sweep
  std::vector<Peak> peaks;    ///< e.g. find_peaks(spectrum).peaks; height is ε_local at resonance
};

struct TrackingOptions {
  /// A peak may continue a mode only if |ω_peak − ω_mode| ≤ max_relative_shift · ω_mode, where
  /// ω_mode is the mode's frequency at the previous step it was seen.
  double max_relative_shift = 0.1;
};

enum class ModeFate {
  Continuing,  ///< seen at the last step
  Merged,      ///< its nearest peak was claimed by another mode
  Vanished,    ///< no peak within max_relative_shift
};

struct TrackedMode {
  int id = 0;                        ///< 0, 1, ... in order of first appearance, then of frequency
  std::vector<std::size_t> steps;    ///< indices of the steps where the mode was seen
  std::vector<double> drive_strain;  ///< ε_drive at those steps
  std::vector<double> omega;         ///< resonance frequency, rad/s
  std::vector<double> peak_height;   ///< peak height (ε_local at resonance)
  ModeFate fate = ModeFate::Continuing;
  std::optional<int> merged_into;       ///< id of the mode that took the peak, if Merged
  std::optional<std::size_t> end_step;  ///< first step at which it was missing
};

struct ModeTracking {
  std::vector<TrackedMode> modes;
};

/// Tracks modes through steps ordered by increasing drive strain.
///
/// Rule: the modes are started from the peaks of step 0. At each later step every (live mode,
/// peak) pair with relative distance d = |ω_peak − ω_mode|/ω_mode ≤ max_relative_shift is a
/// candidate; pairs are accepted greedily in increasing d, each mode and each peak at most once
/// (global nearest-frequency assignment). An unmatched live mode whose nearest candidate peak was
/// taken by another mode is Merged into that mode; one with no candidate peak Vanished; either
/// way it ends there. Unmatched peaks start new modes. Throws gs::InputError for no steps, drive
/// strains not strictly increasing, non-positive max_relative_shift, or a non-finite peak.
ModeTracking track_modes(std::span<const AmplitudeStep> steps, const TrackingOptions& options = {});

}  // namespace gs::analysis
