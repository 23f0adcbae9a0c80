#pragma once
// Effective radius and mass of a contact (paper, after Eq. 5): 1/R* = 1/R_i + 1/R_j and
// 1/m* = 1/m_i + 1/m_j. For a bead on a wall R* = R_i and m* = m_i (the wall is a flat, infinitely
// heavy body of the bead material).

#include "core/types.hpp"

namespace gs::dem {

inline Real effective_radius(Real ri, Real rj) {
  return ri * rj / (ri + rj);
}
inline Real effective_mass(Real mi, Real mj) {
  return mi * mj / (mi + mj);
}

}  // namespace gs::dem
