#include "analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string_view>

#include "core/error.hpp"

namespace gs::analysis {
namespace {

void check_value(double v, std::size_t i, std::string_view what) {
  if (!std::isfinite(v)) {
    throw InputError(
        msg("Sweep point ", i, " has ", what, " = ", v, "; every sweep value must be finite."));
  }
}

/// All-or-none rule for an optional column; returns whether the column is present.
bool optional_present(std::span<const SweepPoint> pts, std::optional<double> SweepPoint::*field,
                      std::string_view what) {
  const bool first = (pts[0].*field).has_value();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if ((pts[i].*field).has_value() != first) {
      throw InputError(msg("Sweep point ", i, (first ? " lacks " : " has "), what,
                           " while point 0 ", (first ? "has" : "lacks"),
                           " it; give it for all points or for none."));
    }
    if (first) check_value(*(pts[i].*field), i, what);
  }
  return first;
}

}  // namespace

Spectrum build_spectrum(std::span<const SweepPoint> points) {
  if (points.empty())
    throw InputError("The sweep has no frequency points; at least one is needed.");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SweepPoint& p = points[i];
    check_value(p.omega, i, "ω");
    check_value(p.local_strain, i, "ε_local");
    check_value(p.phase, i, "phase");
    check_value(p.drive_strain, i, "ε_drive");
    if (!(p.omega > 0.0)) {
      throw InputError(msg("Sweep point ", i, " has ω = ", p.omega, " rad/s; ω must be positive."));
    }
    if (p.local_strain < 0.0) {
      throw InputError(msg("Sweep point ", i, " has ε_local = ", p.local_strain,
                           "; an amplitude cannot be negative."));
    }
    if (!(p.drive_strain > 0.0)) {
      throw InputError(msg("Sweep point ", i, " has ε_drive = ", p.drive_strain,
                           "; the drive strain must be positive to form ε_local/ε_drive."));
    }
  }
  const bool has_z = optional_present(points, &SweepPoint::coordination, "⟨Z_c⟩");
  const bool has_scr = optional_present(points, &SweepPoint::slipping_ratio, "⟨SCR⟩");
  const bool has_ek = optional_present(points, &SweepPoint::kinetic_energy, "E_kin");

  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return points[a].omega < points[b].omega; });
  Spectrum s;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const SweepPoint& p = points[order[k]];
    if (k > 0 && p.omega == s.omega.back()) {
      throw InputError(msg("Sweep points ", order[k - 1], " and ", order[k], " share ω = ", p.omega,
                           " rad/s; each frequency must appear once."));
    }
    s.omega.push_back(p.omega);
    s.local_strain.push_back(p.local_strain);
    s.phase.push_back(p.phase);
    s.drive_strain.push_back(p.drive_strain);
    s.transfer.push_back(p.local_strain / p.drive_strain);
    if (has_z) s.coordination.push_back(*p.coordination);
    if (has_scr) s.slipping_ratio.push_back(*p.slipping_ratio);
    if (has_ek) s.kinetic_energy.push_back(*p.kinetic_energy);
  }
  return s;
}

}  // namespace gs::analysis
