#pragma once
// Every result as a Table of named double columns, the form the io layer writes to HDF5 (this
// library writes no HDF5 itself). Scalar results become one-row tables; enums and flags become
// 0/1/2 codes documented per function; empty optionals become NaN.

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
#include "analysis/table.hpp"

namespace gs::analysis {

/// One row; harmonic k ≥ 1 as columns amplitude_k, phase_k.
Table to_table(const SineFit& f);
/// One row: omega, mean, amplitude, phase, plus the SineFit columns prefixed fit_.
Table to_table(const OscillationFit& f);
/// One row per slab: y, mean_height, amplitude, phase, signed_amplitude.
Table to_table(const ModeShape& m);
/// One row per frequency; optional columns only if present.
Table to_table(const Spectrum& s);
/// One row per peak; half_power_width and q_factor NaN when unresolved; refined and
/// window_clipped as 0/1.
Table to_table(const PeakSearch& s);
/// Long format, one row per (mode, step): mode_id, step, drive_strain, omega, peak_height,
/// fate (0 continuing, 1 merged, 2 vanished), merged_into (−1 if none), end_step (−1 if none).
Table to_table(const ModeTracking& t);
/// One row: onset (NaN if none), plateau_omega, threshold_omega, bracket_index (−1 if none).
Table to_table(const SofteningOnset& s);
/// The master curve: master_strain, master_omega, master_count; the scalar collapse numbers are
/// in collapse_summary_table.
Table to_table(const HertzCollapse& h);
/// One row: spread_scaled, spread_unscaled, quality (NaN when empty), overlap point counts.
Table collapse_summary_table(const HertzCollapse& h);
/// One row of the CycleFit fields.
Table to_table(const CycleFit& f);
/// One row: relation (0 paper_as_written, 1 uniaxial_strain), young, poisson, bulk,
/// shear_modulus, and both cycle fits prefixed compression_ and shear_.
Table to_table(const ElasticModuli& m);
/// One row of the PowerLawFit fields.
Table to_table(const PowerLawFit& f);
/// One row; density_kind 0 grain, 1 packing.
Table to_table(const SoundSpeed& s);

}  // namespace gs::analysis
