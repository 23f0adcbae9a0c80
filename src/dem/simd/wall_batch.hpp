#pragma once
// The touching bead-wall contacts of one block of beads on one wall, gathered into lanes for the
// wall pass (wall_kernel_lanes.hpp): plain data, as every instruction set's pass takes it.
//
// A wall is a plane of the bead material with inward normal (0, n_y, 0), so a wall contact is
// the contact law of the bead pairs on a flat partner that does not spin: the tangential spring
// acts at lever R - delta/2 on the bead and none on the wall, the rolling torque with lever R, as
// in LIGGGHTS 3.8 (surface_model_default.h, rolling_model_cdt.h: reff = radius for a wall;
// measured against it in ARCHITECTURE.md).
//
// Why gathered: one contact at a time, inside the bead updates, a block at a wall costs two to
// three times a block inside (measured on the 4100-bead bench: about 7 % of the force pass), the
// law's square roots and divisions waiting on one another; a lane group at a time they overlap.

#include <cstddef>
#include <cstdint>

#include "core/types.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

/// The law's constants and the wall's side.
struct WallLawArgs {
  Real dt = 0;  ///< [s]
  Real shear_to_normal = 0, tangential_damping_ratio = 0, friction = 0, rolling_friction = 0;
  Real n_y = 0;  ///< the wall's inward normal (+1 bottom, -1 top)
};

struct WallBatch {
  /// A block's beads, and a lane group of padding.
  static constexpr std::size_t kBeads = 128, kCapacity = kBeads + CandidateLanes::kLanes;
  std::size_t count = 0;  ///< touching contacts; entries up to the next lane group are padding
  Index bead[kCapacity];  ///< the bead of each contact
  // In: per contact, as the law takes it. v: the bead's velocity less the wall's [m/s].
  alignas(64) Real overlap[kCapacity];  ///< [m], > 0
  alignas(64) Real radius[kCapacity];   ///< [m]
  alignas(64) Real v_x[kCapacity];
  alignas(64) Real v_y[kCapacity];
  alignas(64) Real v_z[kCapacity];
  alignas(64) Real w_x[kCapacity];  ///< the bead's spin [rad/s]
  alignas(64) Real w_y[kCapacity];
  alignas(64) Real w_z[kCapacity];
  alignas(64) Real normal[kCapacity];   ///< ContactCoefficients::normal
  alignas(64) Real damping[kCapacity];  ///< ContactCoefficients::damping
  // In and out: the tangential history [m] (read and written only with friction).
  alignas(64) Real xi_x[kCapacity];
  alignas(64) Real xi_y[kCapacity];
  alignas(64) Real xi_z[kCapacity];
  // Out: the force and torque on the bead [N], [N m], and whether the contact slips.
  alignas(64) Real force_x[kCapacity];
  alignas(64) Real force_y[kCapacity];
  alignas(64) Real force_z[kCapacity];
  alignas(64) Real torque_x[kCapacity];
  alignas(64) Real torque_y[kCapacity];
  alignas(64) Real torque_z[kCapacity];
  std::uint8_t slipping[kCapacity];

  /// Fills the entries from count to the next whole lane group of the widest pass
  /// (CandidateLanes::kLanes, a multiple of every pass's width) with copies of entry 0 (count
  /// > 0), so that every lane of the last group computes a real contact, whose results are
  /// never read.
  void pad() {
    for (std::size_t e = count; e % CandidateLanes::kLanes != 0; ++e) {
      bead[e] = bead[0];
      overlap[e] = overlap[0];
      radius[e] = radius[0];
      v_x[e] = v_x[0];
      v_y[e] = v_y[0];
      v_z[e] = v_z[0];
      w_x[e] = w_x[0];
      w_y[e] = w_y[0];
      w_z[e] = w_z[0];
      normal[e] = normal[0];
      damping[e] = damping[0];
      xi_x[e] = xi_x[0];
      xi_y[e] = xi_y[0];
      xi_z[e] = xi_z[0];
    }
  }
};

}  // namespace gs::dem
