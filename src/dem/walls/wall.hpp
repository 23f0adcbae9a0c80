#pragma once
// A plane wall normal to y. The bottom wall faces +y, the top wall -y. Walls are made of the bead
// material (effective modulus as for two beads), with R* = R and m* = m of the touching bead.

#include "core/types.hpp"
#include "dem/walls/motion_law.hpp"

namespace gs::dem {

struct Wall {
  Real y = 0;           ///< plane position [m]
  Real x = 0;           ///< tangential offset along x (shear cycles) [m]
  Real velocity_y = 0;  ///< mean velocity over the current step, used in contact damping [m/s]
  Real velocity_x = 0;  ///< [m/s]
  MotionLaw normal_law = FixedLaw{};
  MotionLaw tangential_law = FixedLaw{};  ///< any law but ServoLaw
  // Force the beads exert on the wall at the last evaluation, and how many touch it.
  Vec3 force = Vec3::Zero();  ///< [N]
  Index contacts = 0;
};

}  // namespace gs::dem
