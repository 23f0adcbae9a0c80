#pragma once
// The onset of a resonance on an upward sweep: where the response first rises to a given
// fraction of its top. A softened resonance is a noisy plateau whose highest point moves between
// its maxima, 10 to 15 % apart, when the sweep's grid moves by half a step (docs/accuracy.md,
// "The softened regime's floor"); the steep rise into it moves far less (about 1 to 1.5 % across
// sweep paths into the same resonance, "Refining the rise into a softened resonance"). So the
// onset is reported beside the peak.

#include <cstddef>
#include <span>

namespace gs::analysis {

/// The default fraction of the top: high enough to sit on the steep part of a softened rise,
/// low enough to stay below the plateau's step-to-step scatter (about 10 %).
inline constexpr double kOnsetFraction = 0.8;

/// On a grid by increasing omega with response y: from the lowest point in [from, top], going
/// up, the first omega at which y reaches fraction * y[top] (linear between grid points; the
/// grid point itself where the rise is reached exactly there). Requires from <= top < size.
double resonance_onset(std::span<const double> omega, std::span<const double> y, std::size_t from,
                       std::size_t top, double fraction = kOnsetFraction);

}  // namespace gs::analysis
