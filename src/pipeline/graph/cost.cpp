#include "pipeline/graph/cost.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/build/random_packing.hpp"

namespace gs::pipeline {

namespace {
constexpr int kSeriesPerSample = 11;  // the scalar series an AC step records, slabs excluded
}

std::int64_t preparation_steps(const params::Preparation& p, Real dt) {
  return std::llround(p.compaction.duration / dt) + std::llround(p.perturbation.duration / dt) +
         std::llround(p.relaxation.duration / dt);
}

Real estimated_height(const protocols::PackingParams& packing) {
  dem::RandomPackingSpec spec;
  spec.count = packing.count;
  spec.radius_small = packing.radius_small;
  spec.radius_large = packing.radius_large;
  spec.mass_fraction_small = packing.mass_fraction_small;
  const std::int64_t small = dem::small_bead_count(spec);
  const Real volume = 4.0 / 3.0 * std::numbers::pi *
                      (Real(small) * std::pow(packing.radius_small, 3) +
                       Real(packing.count - small) * std::pow(packing.radius_large, 3));
  return volume / (0.6 * packing.lx * packing.lz);
}

std::int64_t cycle_steps(const protocols::CycleParams& c, const protocols::PackingParams& packing,
                         Real stress) {
  const Real dt = packing.settings.dt;
  if (c.paper_rate) return 4 * std::llround(c.leg_time / dt);
  const Real speed = 500.0 * std::pow(stress / 695e3, 1.0 / 6.0);
  const Real leg = c.transit_times * estimated_height(packing) / speed;
  return 4 * std::llround(leg / dt);
}

std::int64_t sweep_steps(const params::Sweep& s, Real dt) {
  // A steady-state end can stop a step once both compared windows and N' are behind it: the
  // estimate takes that least length, so it is a lower bound for such sweeps.
  const protocols::SteadyStateEnd& e = s.step.steady_state;
  const Real periods =
      e.enabled
          ? std::min(s.step.periods,
                     std::max({e.min_periods, s.step.averaging_periods, 2 * e.window_periods}))
          : s.step.periods;
  std::int64_t steps = 0;
  for (Real omega : s.omegas) steps += std::llround(periods * 2 * std::numbers::pi / omega / dt);
  const protocols::RefinementSettings& r = s.refinement;
  if (r.enabled && s.omegas.size() > 1) {
    // Assumed: the first two modes are refined on every level, each over a window of
    // 2 half_width factor steps (and as many again around its onset, where that is refined
    // too), at the grid's geometric-mean frequency.
    const Real mid = std::sqrt(s.omegas.front() * s.omegas.back());
    const Real windows_per_mode = r.onset ? 2.0 : 1.0;
    const Real window_steps = 2.0 * r.half_width * r.factor * r.max_levels * 2.0 * windows_per_mode;
    steps += std::llround(window_steps * periods * 2 * std::numbers::pi / mid / dt);
  }
  return steps;
}

std::int64_t sweep_stored_values(const params::Sweep& s) {
  const std::int64_t periods = s.series == SeriesStorage::full
                                   ? s.step.periods
                                   : std::min(s.step.periods, s.step.averaging_periods + 1);
  return std::int64_t(s.omegas.size()) * periods * s.step.samples_per_period *
         (kSeriesPerSample + s.step.probe.slabs);
}

}  // namespace gs::pipeline
