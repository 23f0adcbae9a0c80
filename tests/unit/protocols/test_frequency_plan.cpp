// The frequency plan: the fixed grid step by step, and a coarse grid refined around a resonance
// of known shape until the cubic fit places its top within the tolerance, each refinement
// restarting upward from the coarse step below its window.

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/onset.hpp"
#include "analysis/peaks.hpp"
#include "core/error.hpp"
#include "protocols/frequency_plan.hpp"

namespace gs::protocols {
namespace {

std::vector<Real> grid(Real from, Real to, Real step) {
  std::vector<Real> g;
  for (Real w = from; w <= to * (1 + 1e-12); w += step) g.push_back(w);
  return g;
}

/// Amplitude response of a damped oscillator: resonance omega0, quality factor q.
Real response(Real omega, Real omega0 = 1.5e5, Real q = 6.0) {
  const Real r = omega / omega0;
  return 1.0 / std::sqrt((1 - r * r) * (1 - r * r) + (r / q) * (r / q));
}

/// Where the amplitude response is largest: omega0 sqrt(1 - 1/(2 q^2)).
Real response_top(Real omega0 = 1.5e5, Real q = 6.0) {
  return omega0 * std::sqrt(1 - 1 / (2 * q * q));
}

/// Executes the plan against `y`, returning every executed step.
std::vector<ExecutedStep> execute(const FrequencyPlan& plan, Real (*y)(Real, Real, Real),
                                  std::vector<PlannedStep>* planned = nullptr) {
  std::vector<ExecutedStep> done;
  while (auto next = plan.next(done)) {
    if (planned) planned->push_back(*next);
    done.push_back({next->omega, y(next->omega, 1.5e5, 6.0), next->level});
    if (done.size() > 10000) break;
  }
  return done;
}

TEST(FrequencyPlan, FixedPlanIsTheGridInOrderOnOneChain) {
  const std::vector<Real> g = grid(1e5, 2e5, 1e4);
  const FrequencyPlan plan(g, {});
  std::vector<PlannedStep> planned;
  const auto done = execute(
      plan, [](Real w, Real, Real) { return response(w); }, &planned);
  ASSERT_EQ(done.size(), g.size());
  for (std::size_t k = 0; k < g.size(); ++k) {
    EXPECT_EQ(planned[k].omega, g[k]);
    EXPECT_EQ(planned[k].level, 0);
    EXPECT_EQ(planned[k].start.from, k == 0 ? StepStart::From::entry : StepStart::From::previous);
  }
  const auto accepted = plan.accepted(done);
  ASSERT_EQ(accepted.size(), g.size());
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_EQ(accepted[k], k);
  EXPECT_FALSE(plan.refined());
}

TEST(FrequencyPlan, RefinementPlacesTheResonanceWithinTheTolerance) {
  RefinementSettings s;
  s.enabled = true;
  s.tolerance = 0.002;
  s.max_levels = 3;
  const std::vector<Real> g = grid(6e4, 3e5, 1.6e4);  // about 6 points across the top 10 %
  const FrequencyPlan plan(g, s);
  std::vector<PlannedStep> planned;
  const auto done = execute(
      plan, [](Real w, Real, Real) { return response(w); }, &planned);
  ASSERT_GT(done.size(), g.size()) << "the coarse peak must be refined";

  // Every refinement restarts from the state of an accepted coarser step below its first
  // frequency and then sweeps upward on one chain.
  for (std::size_t k = g.size(); k < planned.size(); ++k) {
    const PlannedStep& p = planned[k];
    EXPECT_GE(p.level, 1);
    if (p.start.from == StepStart::From::step) {
      ASSERT_LT(p.start.index, k);
      EXPECT_LT(done[p.start.index].omega, p.omega);
      EXPECT_LT(done[p.start.index].level, p.level);
    } else {
      ASSERT_EQ(p.start.from, StepStart::From::previous);
      EXPECT_GT(p.omega, planned[k - 1].omega) << "a window sweeps upward";
    }
  }

  // The spectrum: increasing frequencies, the coarse points outside the window kept.
  const auto accepted = plan.accepted(done);
  std::vector<double> w, y;
  for (std::size_t a : accepted) {
    if (!w.empty()) {
      ASSERT_GT(done[a].omega, w.back());
    }
    w.push_back(done[a].omega);
    y.push_back(done[a].local_strain);
  }
  EXPECT_EQ(w.front(), g.front());
  EXPECT_EQ(w.back(), g.back());

  analysis::PeakOptions options;
  options.min_relative_prominence = s.min_relative_prominence;
  options.fit_level = s.fit_level;
  options.fit_half_window = std::size_t(s.fit_half_window);
  const analysis::PeakSearch refined = analysis::find_peaks(w, y, options);
  ASSERT_EQ(refined.peaks.size(), 1u);
  EXPECT_LE(refined.peaks[0].omega_uncertainty, s.tolerance * refined.peaks[0].omega);
  EXPECT_GE(refined.peaks[0].fit_points, std::size_t(s.min_fit_points));
  EXPECT_NEAR(refined.peaks[0].omega, response_top(), 0.003 * response_top());

  std::vector<double> gy;
  for (Real f : g) gy.push_back(response(f));
  const analysis::PeakSearch coarse = analysis::find_peaks(g, gy, options);
  ASSERT_EQ(coarse.peaks.size(), 1u);
  EXPECT_GT(coarse.peaks[0].omega_uncertainty, s.tolerance * coarse.peaks[0].omega)
      << "the test needs a coarse grid the tolerance rejects";
}

TEST(FrequencyPlan, ResumingRecomputesTheSamePlan) {
  RefinementSettings s;
  s.enabled = true;
  const FrequencyPlan plan(grid(6e4, 3e5, 1.6e4), s);
  std::vector<PlannedStep> planned;
  const auto done = execute(
      plan, [](Real w, Real, Real) { return response(w); }, &planned);
  // A plan rebuilt from any prefix of the executed steps asks for the same next step.
  const FrequencyPlan again(grid(6e4, 3e5, 1.6e4), s);
  for (std::size_t k = 0; k < done.size(); ++k) {
    const auto next = again.next(std::span(done).first(k));
    ASSERT_TRUE(next);
    EXPECT_EQ(next->omega, planned[k].omega);
    EXPECT_EQ(next->start.from, planned[k].start.from);
    EXPECT_EQ(next->start.index, planned[k].start.index);
  }
  EXPECT_FALSE(again.next(done));
}

TEST(FrequencyPlan, RejectsStepsItDidNotAskFor) {
  const FrequencyPlan plan(grid(1e5, 2e5, 1e4), {});
  std::vector<ExecutedStep> done{{1e5, 1.0, 0}, {1.15e5, 1.0, 0}};
  EXPECT_THROW(plan.next(done), InputError);
  EXPECT_THROW(FrequencyPlan({2e5, 1e5}, {}), InputError);
  RefinementSettings bad;
  bad.enabled = true;
  bad.factor = 1;
  EXPECT_THROW(FrequencyPlan(grid(1e5, 2e5, 1e4), bad), InputError);
}

TEST(FrequencyPlan, OverlappingWindowsMergeAndFlatSpectraAreLeftAlone) {
  RefinementSettings s;
  s.enabled = true;
  s.half_width = 3;
  // Two resonances two coarse steps apart: one window covers both.
  const std::vector<Real> g = grid(1e5, 3e5, 1e4);
  std::vector<double> y;
  for (Real w : g)
    y.push_back(std::exp(-std::pow((w - 1.6e5) / 1.2e4, 2)) +
                std::exp(-std::pow((w - 2.0e5) / 1.2e4, 2)));
  const auto windows = refinement_windows(g, y, s);
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_LT(windows[0].omegas.front(), 1.6e5);
  EXPECT_GT(windows[0].omegas.back(), 2.0e5);
  const std::vector<double> flat(g.size(), 1.0);
  EXPECT_TRUE(refinement_windows(g, flat, s).empty());
}

/// A softened spectrum: a broad plateau whose every point carries its own noise, so a finer
/// sampling shows more local maxima (a deterministic hash of the frequency stands for the noise).
Real noisy_plateau(Real omega, Real, Real) {
  const Real noise = std::sin(omega * 12.9898) * 43758.5453;
  return std::exp(-std::pow((omega - 1.0e5) / 1.5e4, 4)) *
         (1.0 + 0.2 * (noise - std::floor(noise)));
}

TEST(FrequencyPlan, LaterPassesOnlyFollowThePeaksAlreadyFound) {
  RefinementSettings s;
  s.enabled = true;
  s.max_levels = 4;
  s.min_relative_prominence = 0.02;
  const FrequencyPlan plan(grid(6e4, 1.5e5, 3.8e3), s);
  std::vector<PlannedStep> planned;
  const auto done = execute(plan, noisy_plateau, &planned);
  // A window's first step restarts from a saved state (or the entry); the others follow on.
  std::vector<int> windows(std::size_t(s.max_levels) + 1, 0);
  for (const PlannedStep& p : planned)
    if (p.level > 0 && p.start.from != StepStart::From::previous) ++windows[std::size_t(p.level)];
  ASSERT_GT(windows[1], 0) << "the plateau's coarse maxima must be refined";
  // Each pass refines at most one peak per window of the pass before, so no pass outgrows it
  // however many maxima the finer sampling reveals.
  for (int level = 2; level <= s.max_levels; ++level)
    EXPECT_LE(windows[std::size_t(level)], windows[std::size_t(level - 1)]) << "level " << level;
  // Without the rule the fine passes would chase the plateau's noise: the refined spectrum holds
  // more prominent maxima than the coarse one had.
  std::vector<double> w, y;
  for (std::size_t a : plan.accepted(done)) {
    w.push_back(done[a].omega);
    y.push_back(done[a].local_strain);
  }
  analysis::PeakOptions options;
  options.min_relative_prominence = s.min_relative_prominence;
  const auto refined_peaks = analysis::find_peaks(w, y, options).peaks.size();
  std::vector<double> coarse_y;
  const std::vector<Real> g = grid(6e4, 1.5e5, 3.8e3);
  for (Real f : g) coarse_y.push_back(noisy_plateau(f, 0, 0));
  EXPECT_GT(refined_peaks, analysis::find_peaks(g, coarse_y, options).peaks.size());
}

/// A softened resonance as an upward sweep shows it: a steep rise (over about 1e3 rad/s) at
/// 9e4 rad/s into a noisy plateau that falls off above 1.1e5 rad/s.
Real rise_into_plateau(Real omega, Real, Real) {
  const Real noise = std::sin(omega * 12.9898) * 43758.5453;
  const Real rise = 0.1 + 0.9 / (1 + std::exp(-(omega - 9.0e4) / 500.0));
  const Real fall = omega > 1.1e5 ? std::exp(-(omega - 1.1e5) / 5e3) : 1.0;
  return rise * fall * (1.0 + 0.15 * (noise - std::floor(noise)));
}

/// The plan's reading of the onset of the highest peak of an accepted spectrum.
double highest_onset(std::span<const double> w, std::span<const double> y) {
  analysis::PeakOptions options;
  options.min_relative_prominence = 0.1;
  const auto peaks = analysis::find_peaks(w, y, options).peaks;
  const analysis::Peak* top = nullptr;
  for (const auto& p : peaks)
    if (!top || p.grid_height > top->grid_height) top = &p;
  if (!top) return std::nan("");
  return peak_onset(w, y, *top).value_or(std::nan(""));
}

TEST(FrequencyPlan, PeakOnsetIsTheRiseAndALesserMaximumHasNone) {
  // Rise through 0.8 of the top between 3 and 4, then a plateau with a lesser maximum at 6.
  const std::vector<double> w = {1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> y = {0.1, 0.2, 0.5, 0.9, 1.0, 0.95, 0.97, 0.3};
  analysis::PeakOptions options;
  options.min_relative_prominence = 0.0;
  const auto peaks = analysis::find_peaks(w, y, options).peaks;
  ASSERT_EQ(peaks.size(), 2u);
  const std::optional<double> onset = peak_onset(w, y, peaks[0]);
  ASSERT_TRUE(onset.has_value());
  EXPECT_DOUBLE_EQ(*onset, 3 + (0.8 - 0.5) / (0.9 - 0.5));
  EXPECT_FALSE(peak_onset(w, y, peaks[1]).has_value())
      << "between the higher top and the lesser maximum at 7, y stays above 0.8 of it";
}

TEST(FrequencyPlan, OnsetRefinementPlacesTheRiseWithinTheTolerance) {
  // The reference: the paper's grid (190 rad/s) over the whole window.
  const std::vector<Real> fine = grid(6e4, 1.3e5, 190);
  std::vector<double> fy;
  for (Real f : fine) fy.push_back(rise_into_plateau(f, 0, 0));
  const double reference = highest_onset(fine, fy);
  ASSERT_NEAR(reference, 9.0e4, 2e3);

  RefinementSettings s;
  s.enabled = true;
  s.onset = true;
  s.tolerance = 0.005;
  const FrequencyPlan plan(grid(6e4, 1.3e5, 1900), s);
  std::vector<PlannedStep> planned;
  const auto done = execute(plan, rise_into_plateau, &planned);
  std::vector<double> w, y;
  for (std::size_t a : plan.accepted(done)) {
    w.push_back(done[a].omega);
    y.push_back(done[a].local_strain);
  }
  const double onset = highest_onset(w, y);
  EXPECT_NEAR(onset, reference, 0.01 * reference);
  // The accepted grid around the onset is at most the tolerance apart.
  std::size_t k = 0;
  while (k + 1 < w.size() && w[k + 1] < onset) ++k;
  ASSERT_LT(k + 1, w.size());
  EXPECT_LE(w[k + 1] - w[k], s.tolerance * onset * (1 + 1e-12));
  // Every window restarts upward from the coarse step below it, never from a higher frequency.
  for (std::size_t j = 0; j < planned.size(); ++j)
    if (planned[j].start.from == StepStart::From::step) {
      EXPECT_LT(done[planned[j].start.index].omega, planned[j].omega);
    }
  // Without it, the same plan leaves the rise on the coarse grid.
  RefinementSettings peak_only = s;
  peak_only.onset = false;
  const FrequencyPlan coarse(grid(6e4, 1.3e5, 1900), peak_only);
  const auto coarse_done = execute(coarse, rise_into_plateau);
  std::vector<double> cw;
  for (std::size_t a : coarse.accepted(coarse_done)) cw.push_back(coarse_done[a].omega);
  std::size_t m = 0;
  while (m + 1 < cw.size() && cw[m + 1] < onset) ++m;
  EXPECT_GT(cw[m + 1] - cw[m], s.tolerance * onset);
}

}  // namespace
}  // namespace gs::protocols
