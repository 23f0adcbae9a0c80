#pragma once
// The documented safe time step (docs/stability.md): velocity Verlet integrates an oscillator of
// angular frequency w stably only for w dt < 2. The stiffest oscillator a run accepts is one
// contact between two of its smallest beads at the largest overlap it accepts (overlap_limit x
// r_min; a deeper overlap stops the run):
//   normal:      k_n = dF_n/d(delta) = 2 Y* sqrt(R* delta),   w_n^2 = k_n / m*,   m* = m / 2;
//   tangential:  k_t = 8 G* sqrt(R* delta), acting on the contact point, which moves with both
//                beads' translation and spin (lever r): w_t^2 = k_t (2/m + 2 r^2/I) = 7 k_t/m
//                for solid spheres (I = 2/5 m r^2).
// dt_c = 2 / max(w_n, w_t) is that contact's stability limit. A packed bead has several contacts,
// which raises its highest frequency, while a confined packing's overlaps are far below the
// limit, which lowers it; the stress suite measures where the packed benchmark state blows up
// (tests/validation/test_stability.cpp). Runs warn above the safe step and refuse far above it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "dem/material.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem {

struct TimeStepRule {
  Real normal_stiffness = 0;                       ///< k_n at the overlap limit [N/m]
  Real tangential_stiffness = 0;                   ///< k_t at the overlap limit [N/m]
  Real smallest_mass = 0;                          ///< m of the smallest bead [kg]
  Real critical = 0;                               ///< dt_c = 2 / max(w_n, w_t) [s]
  Real safe() const { return 0.5 * critical; }     ///< above it a run warns [s]
  Real refused() const { return 2.0 * critical; }  ///< above it a run is refused [s]
};

/// The rule for beads of `material` whose smallest radius is `smallest_radius` [m].
inline TimeStepRule time_step_rule(const Material& material, Real smallest_radius,
                                   Real overlap_limit) {
  const ContactConstants c = make_contact_constants(material);
  const Real r = smallest_radius, r_eff = 0.5 * r, delta = overlap_limit * r;
  TimeStepRule rule;
  rule.smallest_mass = material.density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  rule.normal_stiffness = 2.0 * c.effective_youngs * std::sqrt(r_eff * delta);
  rule.tangential_stiffness = 8.0 * c.effective_shear * std::sqrt(r_eff * delta);
  const Real w_n2 = rule.normal_stiffness / (0.5 * rule.smallest_mass);
  // Without friction there is no tangential spring.
  const Real w_t2 =
      material.friction > 0 ? 7.0 * rule.tangential_stiffness / rule.smallest_mass : 0;
  rule.critical = 2.0 / std::sqrt(std::max(w_n2, w_t2));
  return rule;
}

/// The rule for a state's beads; none for a state without beads.
inline std::optional<TimeStepRule> time_step_rule(const DemState& s) {
  const std::vector<Real>& r = s.particles.radius;
  if (r.empty()) return std::nullopt;
  return time_step_rule(s.material, *std::min_element(r.begin(), r.end()),
                        s.settings.overlap_limit);
}

/// A time in a message, to 4 significant digits (the rule is not more precise than that).
inline std::string seconds_text(Real t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g s", t);
  return buffer;
}

/// What a refusal of `dt` says it expected.
inline std::string time_step_limit_text(const TimeStepRule& rule) {
  return msg("a time step of at most ", seconds_text(rule.refused()),
             " (2 dt_c; dt_c = ", seconds_text(rule.critical),
             " is velocity Verlet's stability limit for a contact of the smallest beads at the "
             "overlap limit, docs/stability.md; steps above ",
             seconds_text(rule.safe()), " are accepted with a warning)");
}

/// A warning for a step above the safe one (empty when dt is within it).
inline std::string time_step_warning(Real dt, const TimeStepRule& rule) {
  if (!(dt > rule.safe())) return "";
  return msg("dt = ", dt, " s is above the safe time step ", rule.safe(),
             " s = dt_c / 2 (dt_c = ", rule.critical,
             " s, docs/stability.md): contacts between the smallest beads may be integrated "
             "inaccurately or blow up");
}

}  // namespace gs::dem
