#pragma once
// Constant per-bead loads a scene may add to the contact forces (LIGGGHTS fix addforce and fix
// setforce): an external force added to each listed bead's force sum, and chosen force
// components of listed beads set to zero after the whole sum (contacts, air damping, gravity,
// external force). Torques are never changed. A scene without loads leaves both arrays empty,
// and the stepper then compiles the bead pass without them (dem/stepper.cpp).

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

struct BeadLoads {
  std::vector<Vec3> external_force;  ///< per bead slot [N]; empty: no external forces
  /// Per bead slot, bit a (0: x, 1: y, 2: z) set: that force component is held at zero;
  /// empty: no constraints.
  std::vector<std::uint8_t> zeroed_force_axes;

  bool empty() const { return external_force.empty() && zeroed_force_axes.empty(); }
};

}  // namespace gs::dem
