#pragma once
// A small packing whose beads touch each other and the walls, across the periodic boundaries
// too, with random velocities and spins, for tests that need every contact term at work.

#include "core/rng.hpp"
#include "dem/build/random_packing.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem::testing {

/// Scales bead k's radius by `factor` at the same density: its mass and inertia follow.
inline void scale_bead(Particles& p, std::size_t k, Real factor) {
  p.radius[k] *= factor;
  p.mass[k] *= factor * factor * factor;
  p.inv_mass[k] = 1 / p.mass[k];
  p.inv_inertia[k] = 1 / (0.4 * p.mass[k] * p.radius[k] * p.radius[k]);
}

/// 150 beads inserted at random in a 4 x 4 mm cell, then grown by 4 % so that many touch each
/// other and the walls, across the periodic boundaries too; random spins make the tangential and
/// rolling terms act.
inline DemState overlapping_packing() {
  DemState s;
  s.box = PeriodicBox(4e-3, 4e-3);
  s.walls[bottom].y = 0;
  s.walls[top].y = 5e-3;
  RandomPackingSpec spec;
  spec.count = 150;
  spec.seed = 5;
  spec.y_low = 0;
  spec.y_high = 5e-3;
  insert_random_packing(s, spec);
  Particles& p = s.particles;
  const CounterRng rng(3, 1);
  for (std::size_t k = 0; k < p.size(); ++k) {
    scale_bead(p, k, 1.04);
    p.velocity[k] = 1e-3 * Vec3(rng.uniform(3 * k) - 0.5, rng.uniform(3 * k + 1) - 0.5,
                                rng.uniform(3 * k + 2) - 0.5);
    p.angular_velocity[k] = 10 * Vec3(rng.uniform(3 * k + 1000) - 0.5, 0, 0);
  }
  return s;
}

}  // namespace gs::dem::testing
