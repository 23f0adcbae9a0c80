#pragma once
// Every result as a ColumnTable (core/column_table.hpp) of named double columns with their units,
// the form the io layer writes to HDF5 (this library writes no HDF5 itself). Scalar results become
// one-row tables; enums and flags become 0/1/2 codes documented per function; empty optionals
// become NaN.

#include "analysis/fields.hpp"
#include "analysis/hertz_scaling.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/power_law.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/softening.hpp"
#include "analysis/sound_speed.hpp"
#include "analysis/spectrum.hpp"
#include "core/column_table.hpp"

namespace gs::analysis {

/// One row of a scalar result (analysis/fields.hpp: sine and oscillation fits, cycle fits,
/// moduli, power laws, sound speed): its fields in order, nested results' columns prefixed with
/// their name and "_", an enumeration as its code (ElasticModuli::relation: 0 paper_as_written,
/// 1 uniaxial_strain; SoundSpeed::density_kind: 0 grain, 1 packing), an empty optional as NaN, a
/// SineFit's harmonics k >= 1 as columns amplitude_k, phase_k.
template <ScalarResult T>
ColumnTable to_table(const T& result);

/// One row per slab: y, mean_height, amplitude, phase, signed_amplitude.
ColumnTable to_table(const ModeShape& m);
/// One row per frequency; optional columns only if present.
ColumnTable to_table(const Spectrum& s);
/// One row per peak; half_power_width and q_factor NaN when unresolved; refined and
/// window_clipped as 0/1.
ColumnTable to_table(const PeakSearch& s);
/// Long format, one row per (mode, step): mode_id, step, drive_strain, omega, peak_height,
/// fate (0 continuing, 1 merged, 2 vanished), merged_into (−1 if none), end_step (−1 if none).
ColumnTable to_table(const ModeTracking& t);
/// One row: onset (NaN if none), plateau_omega, threshold_omega, bracket_index (−1 if none).
ColumnTable to_table(const SofteningOnset& s);
/// The master curve: master_strain, master_omega, master_count; the scalar collapse numbers are
/// in collapse_summary_table.
ColumnTable to_table(const HertzCollapse& h);
/// One row: spread_scaled, spread_unscaled, quality (NaN when empty), overlap point counts.
ColumnTable collapse_summary_table(const HertzCollapse& h);

}  // namespace gs::analysis
