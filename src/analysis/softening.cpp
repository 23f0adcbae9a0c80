#include "analysis/softening.hpp"

#include <cmath>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

SofteningOnset softening_onset(std::span<const double> x, std::span<const double> omega,
                               const SofteningOptions& options) {
  detail::require_same_size(x, "The strain array", omega, "the resonance frequency array");
  if (!(options.drop_fraction > 0.0 && options.drop_fraction < 1.0)) {
    throw InputError(msg("drop_fraction is ", options.drop_fraction,
                         "; a fraction strictly between 0 and 1 was expected (e.g. 0.01)."));
  }
  if (options.plateau_points < 1) {
    throw InputError("plateau_points is 0; at least one point must define the plateau.");
  }
  detail::require_min_size(x, options.plateau_points + 1, "The softening series",
                           "(the plateau points and at least one more)");
  detail::require_finite(x, "The strain array");
  detail::require_finite(omega, "The resonance frequency array");
  detail::require_positive(x, "The strain array");
  detail::require_positive(omega, "The resonance frequency array");

  SofteningOnset out;
  double sum = 0.0;
  for (std::size_t i = 0; i < options.plateau_points; ++i) sum += omega[i];
  out.plateau_omega = sum / static_cast<double>(options.plateau_points);
  out.threshold_omega = (1.0 - options.drop_fraction) * out.plateau_omega;
  for (std::size_t i = 0; i < options.plateau_points; ++i) {
    if (omega[i] < out.threshold_omega) {
      throw InputError(msg("Plateau point ", i, " has ω = ", omega[i],
                           " rad/s, already below the softening threshold ", out.threshold_omega,
                           " rad/s; the first ", options.plateau_points,
                           " points do not form a flat low-amplitude plateau (use fewer plateau "
                           "points or a larger drop_fraction)."));
    }
  }
  for (std::size_t i = options.plateau_points; i < x.size(); ++i) {
    if (omega[i] > out.threshold_omega) continue;
    // omega[i] ≤ threshold ≤ omega[i − 1]; equal ends can only both sit on the threshold.
    const double drop = omega[i - 1] - omega[i];
    const double f = drop > 0.0 ? (omega[i - 1] - out.threshold_omega) / drop : 0.0;
    out.bracket_index = i;
    if (options.log_interpolation) {
      out.onset = std::exp(std::log(x[i - 1]) + f * (std::log(x[i]) - std::log(x[i - 1])));
    } else {
      out.onset = x[i - 1] + f * (x[i] - x[i - 1]);
    }
    return out;
  }
  out.note = msg("No softening onset: ω stays above ", out.threshold_omega, " rad/s (",
                 options.drop_fraction * 100.0, " % below the plateau ", out.plateau_omega,
                 " rad/s) up to the largest strain given, ", x.back(), ".");
  return out;
}

SofteningOnset softening_onset(const TrackedMode& mode, StrainAxis axis,
                               const SofteningOptions& options) {
  const auto& xs = axis == StrainAxis::DriveStrain ? mode.drive_strain : mode.peak_height;
  return softening_onset(xs, mode.omega, options);
}

}  // namespace gs::analysis
