#pragma once
// Small dense packings for the bulk tests: random insertion between the walls, then compression
// by a stress servo on the top wall with strong damping, so that the beads end up touching.

#include <cstdint>

#include "dem/state/dem_state.hpp"

namespace gs::validation {

struct PackingRecipe {
  std::int64_t count = 40;
  double lx = 1.8e-3, lz = 1.8e-3;  ///< periodic box [m]
  double insert_height = 6e-3;      ///< insertion slab [0, h] and initial top wall [m]
  std::uint64_t seed = 3;
  double target_stress = 1e5;  ///< servo target during the compression [Pa]
  double max_speed = 2.0;      ///< servo v_max [m/s]
  double gain_p = 0.1;         ///< servo kp [-]
  std::int64_t compression_steps = 150000;
  double dt = 8e-8;  ///< [s]
};

/// The paper's bidisperse glass beads (material defaults), compressed with restitution 0.3 and
/// air damping 1e-5 kg/s; on return the material is the paper's again and the top wall is still
/// servo-controlled.
dem::DemState compressed_packing(const PackingRecipe& recipe, int threads = 1);

/// Maximum over beads of |v| [m/s].
double max_speed(const dem::DemState& state);

}  // namespace gs::validation
