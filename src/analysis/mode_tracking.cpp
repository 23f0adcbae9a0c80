#include "analysis/mode_tracking.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace gs::analysis {
namespace {

struct Pair {
  double distance;
  std::size_t mode;  // index into modes
  std::size_t peak;
};

void start_mode(ModeTracking& t, std::size_t step, const AmplitudeStep& s, const Peak& p) {
  TrackedMode m;
  m.id = static_cast<int>(t.modes.size());
  m.steps.push_back(step);
  m.drive_strain.push_back(s.drive_strain);
  m.omega.push_back(p.omega);
  m.peak_height.push_back(p.height);
  t.modes.push_back(std::move(m));
}

}  // namespace

ModeTracking track_modes(std::span<const AmplitudeStep> steps, const TrackingOptions& options) {
  if (steps.empty()) throw InputError("Mode tracking was given no amplitude steps; at least one.");
  if (!(options.max_relative_shift > 0.0) || !std::isfinite(options.max_relative_shift)) {
    throw InputError(msg("max_relative_shift is ", options.max_relative_shift,
                         "; a positive finite fraction was expected."));
  }
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (!std::isfinite(steps[k].drive_strain) ||
        (k > 0 && !(steps[k].drive_strain > steps[k - 1].drive_strain))) {
      throw InputError(msg("Step ", k, " has drive strain ", steps[k].drive_strain,
                           "; steps must be ordered by strictly increasing finite drive strain."));
    }
    for (std::size_t j = 0; j < steps[k].peaks.size(); ++j) {
      const Peak& p = steps[k].peaks[j];
      if (!std::isfinite(p.omega) || !(p.omega > 0.0) || !std::isfinite(p.height)) {
        throw InputError(msg("Peak ", j, " of step ", k, " has ω = ", p.omega, " rad/s, height ",
                             p.height, "; a positive finite ω and a finite height are needed."));
      }
    }
  }

  ModeTracking t;
  {
    std::vector<Peak> first = steps[0].peaks;
    std::sort(first.begin(), first.end(),
              [](const Peak& a, const Peak& b) { return a.omega < b.omega; });
    for (const Peak& p : first) start_mode(t, 0, steps[0], p);
  }
  for (std::size_t k = 1; k < steps.size(); ++k) {
    const AmplitudeStep& s = steps[k];
    std::vector<std::size_t> live;
    for (std::size_t m = 0; m < t.modes.size(); ++m) {
      if (!t.modes[m].end_step) live.push_back(m);
    }
    std::vector<Pair> pairs;
    for (std::size_t m : live) {
      const double wm = t.modes[m].omega.back();
      for (std::size_t j = 0; j < s.peaks.size(); ++j) {
        const double d = std::abs(s.peaks[j].omega - wm) / wm;
        if (d <= options.max_relative_shift) pairs.push_back({d, m, j});
      }
    }
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
    std::vector<int> peak_owner(s.peaks.size(), -1);  // index into t.modes
    std::vector<bool> mode_done(t.modes.size(), false);
    for (const Pair& pr : pairs) {
      if (mode_done[pr.mode] || peak_owner[pr.peak] >= 0) continue;
      mode_done[pr.mode] = true;
      peak_owner[pr.peak] = static_cast<int>(pr.mode);
      TrackedMode& m = t.modes[pr.mode];
      m.steps.push_back(k);
      m.drive_strain.push_back(s.drive_strain);
      m.omega.push_back(s.peaks[pr.peak].omega);
      m.peak_height.push_back(s.peaks[pr.peak].height);
    }
    for (std::size_t m : live) {
      if (mode_done[m]) continue;
      TrackedMode& mode = t.modes[m];
      mode.end_step = k;
      // pairs is sorted, so the first pair of this mode is its nearest candidate peak.
      const auto it =
          std::find_if(pairs.begin(), pairs.end(), [m](const Pair& pr) { return pr.mode == m; });
      if (it != pairs.end()) {
        mode.fate = ModeFate::Merged;
        mode.merged_into = t.modes[static_cast<std::size_t>(peak_owner[it->peak])].id;
      } else {
        mode.fate = ModeFate::Vanished;
      }
    }
    std::vector<std::size_t> unclaimed;
    for (std::size_t j = 0; j < s.peaks.size(); ++j) {
      if (peak_owner[j] < 0) unclaimed.push_back(j);
    }
    std::sort(unclaimed.begin(), unclaimed.end(),
              [&](std::size_t a, std::size_t b) { return s.peaks[a].omega < s.peaks[b].omega; });
    for (std::size_t j : unclaimed) start_mode(t, k, s, s.peaks[j]);
  }
  return t;
}

}  // namespace gs::analysis
