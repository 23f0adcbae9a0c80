#pragma once
// Run time against error: each variant sweep of a workflow compared with its reference sweep on
// the same prepared sample. A sweep named "<reference>--<variant>" is the variant of the sweep
// named "<reference>"; both must be computed in the cache.

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/cache_store.hpp"

namespace gs::pipeline {

/// What one sweep measured at one resonance, and what the sweep cost.
struct SweepMeasurement {
  double omega = 0, omega_uncertainty = 0;      ///< peak frequency and its 1 sigma [rad/s]
  double local_strain = 0;                      ///< epsilon_local at the peak (the cubic's top)
  double local_strain_uncertainty = 0;          ///< its 1 sigma from the cubic fit
  double q_factor = 0;                          ///< NaN when the half-power width is unresolved
  double coordination = 0, slipping_ratio = 0;  ///< <Z_c>, <SCR> at the step nearest the peak
  /// Where the upward sweep first reaches 0.8 of the grid maximum at the peak, from the lowest
  /// step since the peak before (analysis/onset.hpp) [rad/s]: the measure a softened plateau
  /// defines, whose highest point does not stay put.
  double onset = 0;
  bool refined = true;  ///< the cubic placed the peak (else omega is a grid point)
};

struct SweepCost {
  std::int64_t executed_steps = 0;  ///< frequency steps driven, superseded refinements included
  std::int64_t spectrum_steps = 0;
  std::int64_t dem_steps = 0;
  std::int64_t bead_steps = 0;
  double simulated_time = 0;  ///< [s]
  double wall_seconds = 0;    ///< summed over the steps, on whatever core ran them
};

struct AccuracyRow {
  std::string reference, variant;  ///< sweep group names
  std::uint64_t seed = 0;
  double stress = 0, amplitude = 0, friction = 0, drive_strain = 0;
  int mode = 0;  ///< index of the reference's peak, by increasing frequency
  SweepMeasurement ref, var;
  bool matched = false;  ///< the variant found a peak for this mode
  double omega_error = 0, strain_error = 0, onset_error = 0;  ///< relative to the reference
  SweepCost ref_cost, var_cost;
  double simulated_time_ratio = 0;  ///< reference over variant
  /// DEM steps of the reference over the variant's: the work saved, which a larger time step
  /// changes and the simulated time does not.
  double dem_step_ratio = 0;
};

struct AccuracyComparison {
  std::vector<AccuracyRow> rows;
  std::vector<std::string> notes;  ///< pairs that could not be compared, and why
};

/// Compares every variant with its reference over their first `modes` resonances (the
/// reference's peaks that the cubic placed, by increasing frequency, or its grid maxima when the
/// cubic placed none; the variant's nearest peak to each). A pair whose
/// nodes are not in the cache (not run, or failed) is listed in `notes` instead.
AccuracyComparison compare_sweeps(const Campaign& campaign, const CacheStore& store, int modes = 2);

/// accuracy.csv (one row per pair and mode, SI units) and accuracy.md in `dir`.
void write_accuracy_tables(const AccuracyComparison& c, const std::string& dir);

/// accuracy.png and accuracy.svg from `dir`/accuracy.csv, with matplotlib (see
/// find_plotting_python; throws std::runtime_error naming the package when it is missing).
/// Returns the script's exit status.
int draw_accuracy_figure(const std::string& dir, const std::string& python = "");

}  // namespace gs::pipeline
