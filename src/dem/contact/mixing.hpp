#pragma once
// Effective radius and mass of a contact (paper, after Eq. 5): 1/R* = 1/R_i + 1/R_j and
// 1/m* = 1/m_i + 1/m_j. For a bead on a wall R* = R_i and m* = m_i (the wall is a flat, infinitely
// heavy body of the bead material). The per-contact constants derived from them are computed once
// per list build, not per step.

#include <cmath>

#include "core/types.hpp"
#include "dem/material.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

inline Real effective_radius(Real ri, Real rj) {
  return ri * rj / (ri + rj);
}
inline Real effective_mass(Real mi, Real mj) {
  return mi * mj / (mi + mj);
}

/// Constants of a contact with effective radius R* and mass m*, see ContactCoefficients.
inline ContactCoefficients contact_coefficients(const ContactConstants& c, Real radius_sum,
                                                Real r_eff, Real m_eff) {
  const Real sqrt_r = std::sqrt(r_eff);
  return {radius_sum, (4.0 / 3.0) * c.effective_youngs * sqrt_r,
          c.damping_factor * std::sqrt(2.0 * c.effective_youngs * sqrt_r * m_eff), r_eff};
}

inline ContactCoefficients pair_coefficients(const ContactConstants& c, Real ri, Real rj, Real mi,
                                             Real mj) {
  return contact_coefficients(c, ri + rj, effective_radius(ri, rj), effective_mass(mi, mj));
}

inline ContactCoefficients wall_coefficients(const ContactConstants& c, Real r, Real m) {
  return contact_coefficients(c, r, r, m);
}

}  // namespace gs::dem
