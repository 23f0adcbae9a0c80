#pragma once
// What a pair pass reads and writes, as plain pointers and numbers: the form in which the
// kernels of every instruction set take their arguments. The AVX-512 kernel lives in its own
// translation unit compiled with AVX-512 enabled (pair_kernel_avx512.cpp); passing it only
// plain data keeps any inline library code (std::vector, Eigen) out of that unit, so no
// AVX-512 copy of such a function can be picked by the linker for code that runs on any CPU.

#include <cstddef>
#include <cstdint>

#include "core/types.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

/// What the pair pass reads of one bead, in one record of three aligned 32-byte rows, so that a
/// lane group's beads are a few vector loads transposed across the lanes instead of one gather
/// per field. The pair pass ignores the fourth entry of the velocity and spin rows; the stepper
/// keeps the bead's inverse mass and inertia there, because during a run these records are its
/// state of the beads (dem/stepper.hpp) and its bead updates then read one record.
struct alignas(32) PairBead {
  Real position[3], radius;               ///< [m]
  Real velocity[3], inv_mass;             ///< [m/s], [1/kg]
  Real angular_velocity[3], inv_inertia;  ///< [rad/s], [1/(kg m^2)]
};

/// One pair pass's inputs and outputs: the contact constants it needs, the bead records, and
/// CandidateLanes' arrays (each of padded_size() entries; see dem/state/contacts.hpp).
struct PairKernelArgs {
  Real dt = 0;             ///< [s]
  Real overlap_limit = 0;  ///< fault when a touching overlap exceeds this times the smaller radius
  Real shear_to_normal = 0, tangential_damping_ratio = 0, friction = 0, rolling_friction = 0;
  const PairBead* beads = nullptr;
  const Index *i = nullptr, *j = nullptr, *j_slot = nullptr;
  const std::int8_t *image_x = nullptr, *image_z = nullptr;
  Real box_x = 0, box_z = 0;  ///< [m]
  const Real *radius_sum = nullptr, *normal = nullptr, *damping = nullptr;
  const Real* rolling_lever = nullptr;
  /// The same constants as codes into a table (CandidateLanes::coded), read by the coded passes
  /// instead of the four arrays above.
  const std::uint8_t* pair_code = nullptr;
  const PairTable* pair_table = nullptr;
  Real *xi_x = nullptr, *xi_y = nullptr, *xi_z = nullptr;
  std::uint8_t* status = nullptr;  ///< ContactStatus values
  /// i_side points at candidate i_side_first's record (the stepper's rings place a range of
  /// candidates anywhere); candidate t's j-side record is j_side[j_slot[t]].
  SideResult *i_side = nullptr, *j_side = nullptr;
  std::size_t i_side_first = 0;
};

}  // namespace gs::dem
