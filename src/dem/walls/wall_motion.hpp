#pragma once
// Advancing the walls over one step, and the servo's feedback.

#include <array>

#include "dem/box/periodic_box.hpp"
#include "dem/walls/wall.hpp"

namespace gs::dem {

/// The wall's inward normal along y: +1 for the bottom wall (side 0), -1 for the top (side 1).
inline Real inward_normal_y(int side) {
  return side == 0 ? 1.0 : -1.0;
}

/// Compressive stress the beads exert on the wall at the last evaluation [Pa].
inline Real wall_normal_stress(const Wall& w, int side, const PeriodicBox& box) {
  return -inward_normal_y(side) * w.force.y() / box.area();
}

/// Shear stress sigma_yx on the wall: the x force the beads exert, per area [Pa].
inline Real wall_shear_stress(const Wall& w, const PeriodicBox& box) {
  return w.force.x() / box.area();
}

/// Moves a wall from t to t + dt. Prescribed laws set the position at t + dt exactly and the
/// velocity to the mean over the step; a servo moves at the velocity its controller chose.
void advance_wall(Wall& w, Real t, Real dt);

/// After a force evaluation: the servo's velocity for the next step from the stress it now feels
/// (see ServoLaw for the controller). No-op for other laws.
void update_servo(Wall& w, int side, const PeriodicBox& box, Real dt);

}  // namespace gs::dem
