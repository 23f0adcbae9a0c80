#pragma once
// Per-contact results of the last force evaluation, for output (io/contact_csv.hpp): read from
// the stepper's thin contact list and its ContactRecord after a recorded evaluation, never
// during the steps.

#include <vector>

#include "dem/observe/contact_record.hpp"
#include "dem/state/contacts.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem {

struct ContactReportRow {
  Index i = 0;       ///< bead slot (the first bead; forces are those on it)
  Index j = -1;      ///< partner bead slot, -1 for a wall
  int wall = -1;     ///< WallSide of a wall contact, -1 for a bead partner
  Real overlap = 0;  ///< [m]
  /// The contact's force on bead i split along the contact normal n (from the partner to i)
  /// and across it: normal = (F . n) n, tangential = F - normal [N].
  Vec3 normal_force = Vec3::Zero(), tangential_force = Vec3::Zero();
  /// The contact's torques on bead i and on the partner bead j (zero for a wall) [N m].
  Vec3 torque_i = Vec3::Zero(), torque_j = Vec3::Zero();
  Vec3 xi = Vec3::Zero();  ///< the contact's tangential history after the evaluation [m]
  bool slipping = false;   ///< at the Coulomb limit in that evaluation
};

/// The touching contacts of the last evaluation: bead-bead contacts in (i, j) order (i < j by
/// slot), then wall contacts, bottom then top, by slot. `record` must be valid.
std::vector<ContactReportRow> contact_report(const DemState& state,
                                             const ContactCandidates& candidates,
                                             const ContactRecord& record);

}  // namespace gs::dem
