#pragma once
// The order of a sweep's frequency steps: the paper's fixed grid, or a coarse grid refined
// around every resonance until its frequency is known to a stated precision.
//
// The paper sweeps upward continuously, and in the softened regime the state depends on that
// history. A refinement therefore never jumps down in frequency from where the sweep stands: it
// restarts from the state the coarse step below its window ended in and sweeps up through the
// window again with a finer step. The refined points replace the coarse ones inside the window;
// the coarse points above it keep the state they were measured in.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "analysis/peaks.hpp"
#include "core/types.hpp"

namespace gs::protocols {

struct RefinementSettings {
  bool enabled = false;
  /// A peak is refined until the 1σ uncertainty of its frequency from the cubic fit
  /// (analysis::find_peaks) is at most this fraction of its frequency.
  Real tolerance = 0.005;
  int factor = 4;      ///< a refinement's step is the local step divided by this
  int max_levels = 2;  ///< refinement passes at most
  /// The window refined around a peak: its frequency ± half_width local steps.
  int half_width = 2;
  /// Peaks worth refining: prominence at least this fraction of the spectrum's range (the
  /// noise of a small sample makes many small local maxima).
  Real min_relative_prominence = 0.1;
  /// The cubic's fit window (analysis::PeakOptions::fit_level, fit_half_window). The level
  /// decides: the cap is wide enough that a refined grid still fits the whole top of a peak.
  Real fit_level = 0.9;
  int fit_half_window = 40;
  /// A peak fitted on fewer points is refined whatever its uncertainty: with 5 points the cubic
  /// has one residual degree of freedom, and its uncertainty estimate means little.
  int min_fit_points = 7;
  /// Also refine the rise into every resonance, around its onset (analysis::resonance_onset),
  /// until the local step there is at most `tolerance` of the onset's frequency. A softened
  /// resonance is a jagged plateau whose highest point no plan can place within 1 %, while the
  /// steep rise into it is better placed (docs/accuracy.md measures how well, with and without
  /// this). Off by default, so that a sweep without it keeps its cache key.
  bool onset = false;
};

/// Where a step starts from.
struct StepStart {
  enum class From {
    previous,  ///< the state the previously executed step ended in
    entry,     ///< the sweep's entry state (the prepared sample)
    step,      ///< the state executed step `index` ended in
  };
  From from = From::previous;
  std::size_t index = 0;
};

struct PlannedStep {
  Real omega = 0;
  int level = 0;  ///< 0: the coarse grid; k: the k-th refinement
  StepStart start;
};

/// What the plan needs to know of an executed step.
struct ExecutedStep {
  Real omega = 0;
  Real local_strain = 0;  ///< the probe layer's ε_local amplitude
  int level = 0;
};

/// The whole plan is a pure function of the steps executed so far, so a resumed sweep recomputes
/// where it stands from its step records alone.
class FrequencyPlan {
 public:
  /// `grid`: the coarse (or, without refinement, the only) grid, strictly increasing.
  FrequencyPlan(std::vector<Real> grid, RefinementSettings settings);

  /// The step after `done`, or nullopt when the plan is complete. `done` must be the steps this
  /// plan asked for, in order (throws gs::InputError otherwise).
  std::optional<PlannedStep> next(std::span<const ExecutedStep> done) const;

  /// Indices into `done` of the steps that make the spectrum, by increasing ω: every step not
  /// superseded by a refinement of its window.
  std::vector<std::size_t> accepted(std::span<const ExecutedStep> done) const;

  /// Steps of the coarse grid (all steps of a fixed plan).
  std::size_t grid_size() const { return grid_.size(); }
  const RefinementSettings& settings() const { return settings_; }

  /// Whether the grid is refined: only then does the plan read the steps' responses, restart
  /// from saved states and supersede steps.
  bool refined() const { return settings_.enabled; }

 private:
  struct Walk {
    std::optional<PlannedStep> next;
    std::vector<std::size_t> accepted;
  };
  Walk walk(std::span<const ExecutedStep> done) const;

  std::vector<Real> grid_;
  RefinementSettings settings_;
};

/// The rule by which refinement passes choose their windows, recorded with a refined sweep's
/// parameters: a change of rule changes the steps a refined sweep drives, hence its results.
inline constexpr int kRefinementRule = 2;

/// One refinement window: the finer steps from just above `below_omega` up to `top`.
struct RefinementWindow {
  std::optional<std::size_t> below;  ///< accepted point the window restarts from (none: entry)
  std::vector<Real> omegas;          ///< the window's steps, increasing
  Real top = 0;                      ///< accepted points in (below, top] are superseded
  bool peak = true;                  ///< it holds a peak's top the pass refined
  bool onset = false;                ///< it holds an onset the pass refined
};

/// A frequency range (lo, hi] refined by the previous pass, around a peak's top, its onset, or
/// both (overlapping windows merged).
struct RefinedRange {
  double lo = 0, hi = 0;
  bool peak = true;
  bool onset = false;
};

/// The onset of `peak` of the grid (omega, y), as the plan reads it: analysis::resonance_onset from
/// the lowest point between the peak's top and the nearest point to its left higher than that top
/// (the left base of its prominence). Empty when y does not fall below the onset's level there, as
/// for a lesser maximum on a plateau: such a maximum has no rise of its own.
std::optional<double> peak_onset(std::span<const double> omega, std::span<const double> y,
                                 const analysis::Peak& peak);

/// The windows a refinement pass sweeps, given the accepted spectrum (ω increasing): one per
/// prominent peak whose frequency uncertainty exceeds the tolerance, overlapping windows
/// merged. The first pass (`previous` empty) looks at every peak of the coarse spectrum; a later
/// pass only follows up the highest peak inside each range the previous pass refined around a
/// peak. A softened spectrum is a noisy plateau whose finer sampling shows ever more local
/// maxima; following only the peaks already found keeps every pass at most as large as the one
/// before. With settings.onset, a window also goes around the onset of every peak that rises from
/// below the onset's level (peak_onset), and a later pass follows the onsets inside the previous
/// pass's onset ranges. Exposed for tests.
std::vector<RefinementWindow> refinement_windows(std::span<const double> omega,
                                                 std::span<const double> local_strain,
                                                 const RefinementSettings& settings,
                                                 std::span<const RefinedRange> previous = {});

}  // namespace gs::protocols
