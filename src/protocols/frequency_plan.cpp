#include "protocols/frequency_plan.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "analysis/onset.hpp"
#include "core/error.hpp"

namespace gs::protocols {

FrequencyPlan::FrequencyPlan(std::vector<Real> grid, RefinementSettings settings)
    : grid_(std::move(grid)), settings_(settings) {
  if (grid_.empty()) throw InputError("a frequency plan needs at least one frequency");
  for (std::size_t k = 1; k < grid_.size(); ++k)
    if (!(grid_[k] > grid_[k - 1]))
      throw InputError(msg("a frequency plan's grid must increase: omega[", k, "] = ", grid_[k],
                           " after ", grid_[k - 1]));
  if (settings_.enabled && (settings_.factor < 2 || settings_.max_levels < 1 ||
                            settings_.half_width < 1 || !(settings_.tolerance > 0)))
    throw InputError(
        "refinement needs factor >= 2, max_levels >= 1, half_width >= 1 and a "
        "positive tolerance");
}

std::optional<double> peak_onset(std::span<const double> omega, std::span<const double> y,
                                 const analysis::Peak& peak) {
  const std::size_t top = peak.grid_index;
  std::size_t base = top;
  while (base > 0 && y[base - 1] <= y[top]) --base;
  const double lowest = *std::min_element(y.begin() + base, y.begin() + top + 1);
  if (!(lowest < analysis::kOnsetFraction * y[top])) return std::nullopt;
  return analysis::resonance_onset(omega, y, base, top);
}

std::vector<RefinementWindow> refinement_windows(std::span<const double> omega,
                                                 std::span<const double> local_strain,
                                                 const RefinementSettings& s,
                                                 std::span<const RefinedRange> previous) {
  const std::size_t n = omega.size();
  if (n < 5) return {};
  analysis::PeakOptions options;
  options.min_relative_prominence = s.min_relative_prominence;
  options.fit_level = s.fit_level;
  options.fit_half_window = std::size_t(s.fit_half_window);
  const analysis::PeakSearch search = analysis::find_peaks(omega, local_strain, options);
  std::vector<const analysis::Peak*> candidates;
  if (previous.empty()) {
    for (const analysis::Peak& p : search.peaks) candidates.push_back(&p);
  } else {
    for (const RefinedRange& r : previous) {
      const analysis::Peak* highest = nullptr;
      if (!r.peak) continue;
      for (const analysis::Peak& p : search.peaks)
        if (p.grid_omega > r.lo && p.grid_omega <= r.hi &&
            (!highest || p.grid_height > highest->grid_height))
          highest = &p;
      if (highest && std::find(candidates.begin(), candidates.end(), highest) == candidates.end())
        candidates.push_back(highest);
    }
  }

  struct Span {
    double lo, hi, step;
    bool peak, onset;
  };
  std::vector<Span> spans;
  // The local step around grid index i (the mean of its two neighbouring intervals).
  const auto local_step_at = [&](std::size_t i) {
    const std::size_t a = i > 0 ? i - 1 : 0, b = std::min(n - 1, i + 1);
    return (omega[b] - omega[a]) / double(b - a);
  };
  if (s.onset) {
    // Onsets worth following: every peak's on the first pass, then those inside the previous
    // pass's onset ranges.
    std::vector<double> onsets;
    for (const analysis::Peak& p : search.peaks) {
      const std::optional<double> onset = peak_onset(omega, local_strain, p);
      if (!onset) continue;
      bool follow = previous.empty();
      for (const RefinedRange& r : previous)
        if (r.onset && *onset > r.lo && *onset <= r.hi) follow = true;
      if (follow && std::find(onsets.begin(), onsets.end(), *onset) == onsets.end())
        onsets.push_back(*onset);
    }
    for (double onset : onsets) {
      std::size_t i = 0;  // the grid point nearest the onset
      for (std::size_t k = 1; k < n; ++k)
        if (std::abs(omega[k] - onset) < std::abs(omega[i] - onset)) i = k;
      const double local_step = local_step_at(i);
      if (local_step <= s.tolerance * onset) continue;
      const double fine = local_step / s.factor;
      if (!(fine > 1e-9 * onset)) continue;
      spans.push_back({onset - s.half_width * local_step, onset + s.half_width * local_step, fine,
                       false, true});
    }
  }
  for (const analysis::Peak* candidate : candidates) {
    const analysis::Peak& p = *candidate;
    if (p.refined && p.fit_points >= std::size_t(s.min_fit_points) &&
        p.omega_uncertainty <= s.tolerance * p.omega)
      continue;
    const double local_step = local_step_at(p.grid_index);
    const double centre = p.refined ? p.omega : p.grid_omega;
    const double fine = local_step / s.factor;
    // A step finer than the frequency's rounding cannot be resolved by any sweep.
    if (!(fine > 1e-9 * centre)) continue;
    spans.push_back({centre - s.half_width * local_step, centre + s.half_width * local_step, fine,
                     true, false});
  }
  std::sort(spans.begin(), spans.end(), [](const Span& x, const Span& y) { return x.lo < y.lo; });
  std::vector<Span> merged;
  for (const Span& sp : spans) {
    if (!merged.empty() && sp.lo <= merged.back().hi) {
      merged.back().hi = std::max(merged.back().hi, sp.hi);
      merged.back().step = std::min(merged.back().step, sp.step);
      merged.back().peak = merged.back().peak || sp.peak;
      merged.back().onset = merged.back().onset || sp.onset;
    } else {
      merged.push_back(sp);
    }
  }
  std::vector<RefinementWindow> windows;
  for (const Span& sp : merged) {
    RefinementWindow w;
    std::size_t below = n;
    for (std::size_t j = 0; j < n && omega[j] < sp.lo; ++j) below = j;
    // Without a point below, the window starts at the sweep's first frequency, from the entry
    // state, so it never reaches below the range the sweep was asked for.
    const double base = below < n ? omega[below] : omega[0] - sp.step;
    if (below < n) w.below = below;
    const double top = std::min(sp.hi, omega[n - 1]);
    for (int k = 1;; ++k) {
      const double f = base + k * sp.step;
      if (f > top * (1 + 1e-12)) break;
      w.omegas.push_back(f);
    }
    if (w.omegas.empty()) continue;
    w.top = w.omegas.back();
    w.peak = sp.peak;
    w.onset = sp.onset;
    windows.push_back(std::move(w));
  }
  return windows;
}

FrequencyPlan::Walk FrequencyPlan::walk(std::span<const ExecutedStep> done) const {
  Walk out;
  std::size_t index = 0;
  // Returns true when `planned` is the first step not yet done (and so the walk ends).
  auto visit = [&](const PlannedStep& planned) {
    if (index == done.size()) {
      out.next = planned;
      return true;
    }
    const ExecutedStep& d = done[index];
    if (d.omega != planned.omega || d.level != planned.level)
      throw InputError(msg("executed step ", index, " (omega = ", d.omega, ", level ", d.level,
                           ") is not the step the frequency plan asks for (omega = ", planned.omega,
                           ", level ", planned.level, ")"));
    ++index;
    return false;
  };
  for (std::size_t k = 0; k < grid_.size(); ++k) {
    const StepStart start{k == 0 ? StepStart::From::entry : StepStart::From::previous, 0};
    if (visit({grid_[k], 0, start})) return out;
    out.accepted.push_back(k);
  }
  if (!settings_.enabled) {
    if (index < done.size())
      throw InputError(msg(done.size(), " steps executed, but the fixed plan has ", index));
    return out;
  }
  std::vector<RefinedRange> refined_ranges;
  for (int level = 1; level <= settings_.max_levels; ++level) {
    std::vector<double> w, y;
    for (std::size_t a : out.accepted) {
      w.push_back(done[a].omega);
      y.push_back(done[a].local_strain);
    }
    const std::vector<RefinementWindow> windows =
        refinement_windows(w, y, settings_, refined_ranges);
    if (windows.empty()) break;
    refined_ranges.clear();
    for (const RefinementWindow& win : windows)
      refined_ranges.push_back({win.below ? w[*win.below] : -1.0, win.top, win.peak, win.onset});
    std::vector<std::size_t> accepted = out.accepted;
    for (const RefinementWindow& win : windows) {
      std::vector<std::size_t> fine;
      for (std::size_t j = 0; j < win.omegas.size(); ++j) {
        StepStart start;
        if (j == 0) {
          start = win.below ? StepStart{StepStart::From::step, out.accepted[*win.below]}
                            : StepStart{StepStart::From::entry, 0};
        }
        if (visit({win.omegas[j], level, start})) return out;
        fine.push_back(index - 1);
      }
      const double lo = win.below ? w[*win.below] : -1.0;
      std::erase_if(accepted,
                    [&](std::size_t a) { return done[a].omega > lo && done[a].omega <= win.top; });
      accepted.insert(accepted.end(), fine.begin(), fine.end());
    }
    std::sort(accepted.begin(), accepted.end(),
              [&](std::size_t a, std::size_t b) { return done[a].omega < done[b].omega; });
    out.accepted = std::move(accepted);
  }
  if (index < done.size())
    throw InputError(msg(done.size(), " steps executed, but the refined plan has ", index));
  return out;
}

std::optional<PlannedStep> FrequencyPlan::next(std::span<const ExecutedStep> done) const {
  return walk(done).next;
}

std::vector<std::size_t> FrequencyPlan::accepted(std::span<const ExecutedStep> done) const {
  return walk(done).accepted;
}

}  // namespace gs::protocols
