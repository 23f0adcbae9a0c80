#pragma once
// Random sequential insertion of non-overlapping bidisperse spheres between the walls.

#include <cstdint>

#include "dem/state/dem_state.hpp"

namespace gs::dem {

struct RandomPackingSpec {
  std::int64_t count = 4100;       ///< beads to insert
  Real radius_small = 3e-4;        ///< r1 [m]
  Real radius_large = 4e-4;        ///< r2 [m]
  Real mass_fraction_small = 0.6;  ///< share of the total mass in r1 beads [-]
  std::uint64_t seed = 1;
  Real y_low = 0, y_high = 2.5e-2;  ///< insertion slab [m]; bead surfaces stay inside it
  std::int64_t max_attempts_per_bead = 200000;
};

struct RandomPackingReport {
  std::int64_t small = 0, large = 0;
  Real packing_fraction = 0;  ///< solid volume over the slab volume [-]
};

/// Bead counts for a mass fraction: n_s r_s^3 / (n_s r_s^3 + n_l r_l^3) = f, rounded to the
/// nearest integer split of `count`.
std::int64_t small_bead_count(const RandomPackingSpec& spec);

/// Total solid volume of the beads the spec would insert [m^3].
Real solid_volume(const RandomPackingSpec& spec);

/// Appends the beads to state.particles (ids continue after existing ones; density from
/// state.material). Large beads are inserted first (random insertion then reaches a denser
/// packing), positions are drawn from a counter-based generator, so a seed gives the same packing
/// on any machine and thread count. Throws InputError
/// when a bead cannot be placed (the slab is too full for random insertion, whose jamming limit is
/// a packing fraction near 0.38).
RandomPackingReport insert_random_packing(DemState& state, const RandomPackingSpec& spec);

}  // namespace gs::dem
