#pragma once
// What a force evaluation leaves for per-contact and per-bead output when the stepper is asked
// to record (Stepper::set_record_contacts): only a run's last step (and evaluate_forces) fills
// it, so the steps in between do no extra work for it.

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

struct ContactRecord {
  bool valid = false;  ///< filled by the state's last force evaluation
  /// Per bead slot: the sum over its contacts (beads and walls) of the force [N] and torque
  /// [N m] on it, without air damping, gravity or external forces, before force constraints.
  std::vector<Vec3> contact_force, contact_torque;
  /// Per bead slot and wall side: the wall contact's force [N] and torque [N m] on the bead,
  /// zero if not touching.
  std::vector<Vec3> wall_force[2], wall_torque[2];
};

}  // namespace gs::dem
