#pragma once
// Cost estimates in DEM steps, from the protocol parameters alone (before anything runs), so
// that `grainsweep status` can say what a campaign costs.

#include <cstdint>

#include "pipeline/graph/stage_params.hpp"

namespace gs::pipeline {

/// Planned steps of the three preparation stages, sum of durations / dt. An upper bound: a
/// stage whose equilibrium criterion holds earlier ends earlier.
std::int64_t preparation_steps(const params::Preparation& p, Real dt);

/// One quasi-static cycle: 4 legs. With paper_rate, leg_time / dt each. Otherwise the protocol
/// sets leg_time = transit_times l_y / c from the prepared sample; here l_y is estimated from the
/// bead volume at a packing fraction of 0.6, and c = 500 m/s (sigma / 695 kPa)^(1/6), the
/// paper's sound speed at 695 kPa with the Hertzian sigma^(1/6) scaling.
std::int64_t cycle_steps(const protocols::CycleParams& c, const protocols::PackingParams& packing,
                         Real stress);

/// Sum over the plan of round(N 2 pi / omega / dt): each step drives N whole periods.
std::int64_t sweep_steps(const params::Sweep& s, Real dt);

/// Doubles a sweep keeps in the cache (its time series, see SeriesStorage).
std::int64_t sweep_stored_values(const params::Sweep& s);

/// Estimated sample height l_y [m] (bead volume / (0.6 lx lz)).
Real estimated_height(const protocols::PackingParams& packing);

}  // namespace gs::pipeline
