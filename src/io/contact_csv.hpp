#pragma once
// Per-contact and per-bead force output of a scene (docs/scene-format.md, "output"), written
// from a recorded force evaluation (dem::Stepper::set_record_contacts).

#include <string>
#include <vector>

#include "dem/observe/contact_record.hpp"
#include "dem/state/contacts.hpp"
#include "io/csv_writer.hpp"

namespace gs::io {

/// contacts.csv: step, time_s, i, j (a bead id, or wall:bottom / wall:top), overlap_m,
/// fnx_N..fnz_N, ftx_N..ftz_N (the force on bead i along and across the contact normal),
/// tix_N_m..tiz_N_m and tjx_N_m..tjz_N_m (the torques on i and on bead j, 0 for a wall),
/// xix_m..xiz_m (the tangential history), slipping (1 at the Coulomb limit).
struct ContactRows {
  static std::vector<std::string> columns();
  static void write(CsvWriter& csv, const dem::DemState& state,
                    const dem::ContactCandidates& candidates, const dem::ContactRecord& record);
};
using ContactCsv = StateCsv<ContactRows>;

/// bead_forces.csv: step, time_s, id, fx_N..fz_N, tx_N_m..tz_N_m: each bead's sum over its
/// contacts (beads and walls), without air damping, gravity or external forces.
struct BeadForceRows {
  static std::vector<std::string> columns();
  static void write(CsvWriter& csv, const dem::DemState& state, const dem::ContactRecord& record);
};
using BeadForceCsv = StateCsv<BeadForceRows>;

}  // namespace gs::io
