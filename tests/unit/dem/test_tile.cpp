// Tiling a periodic packing (src/dem/build/tile): every copy of a bead feels the force and
// torque of the original, since the copies see the same neighbours at the same separations.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/build/random_packing.hpp"
#include "dem/build/tile.hpp"
#include "dem/stepper.hpp"

namespace gs::dem {
namespace {

/// 150 beads inserted at random in a 4 x 4 mm cell, then grown by 4 % so that many touch each
/// other and the walls, across the periodic boundaries too; random spins make the tangential and
/// rolling terms act.
DemState overlapping_packing() {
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
    p.radius[k] *= 1.04;
    p.mass[k] *= 1.04 * 1.04 * 1.04;
    p.inv_mass[k] = 1 / p.mass[k];
    p.inv_inertia[k] = 1 / (0.4 * p.mass[k] * p.radius[k] * p.radius[k]);
    p.velocity[k] = 1e-3 * Vec3(rng.uniform(3 * k) - 0.5, rng.uniform(3 * k + 1) - 0.5,
                                rng.uniform(3 * k + 2) - 0.5);
    p.angular_velocity[k] = 10 * Vec3(rng.uniform(3 * k + 1000) - 0.5, 0, 0);
  }
  return s;
}

TEST(Tile, EveryCopyFeelsTheOriginalsForces) {
  DemState original = overlapping_packing();
  DemState copy = tiled(original, 3);
  ASSERT_EQ(copy.particles.size(), 9 * original.particles.size());
  EXPECT_DOUBLE_EQ(copy.box.lx(), 3 * original.box.lx());
  EXPECT_DOUBLE_EQ(copy.box.lz(), 3 * original.box.lz());

  // A few steps, so that the histories the first steps create are part of the comparison.
  Stepper a(original, 1), b(copy, 1);
  a.run(20);
  b.run(20);
  const std::size_t n = original.particles.size();
  std::map<std::int64_t, std::size_t> slot;
  for (std::size_t k = 0; k < copy.particles.size(); ++k) slot[copy.particles.id[k]] = k;
  std::int64_t max_id = 0;
  for (std::int64_t id : original.particles.id) max_id = std::max(max_id, id + 1);
  double scale = 0, worst = 0;
  for (std::size_t k = 0; k < n; ++k) scale = std::max(scale, original.particles.force[k].norm());
  ASSERT_GT(scale, 0) << "the packing must have contacts";
  for (std::size_t k = 0; k < n; ++k)
    for (std::int64_t image = 0; image < 9; ++image) {
      const std::size_t c = slot.at(original.particles.id[k] + image * max_id);
      worst = std::max(worst, (copy.particles.force[c] - original.particles.force[k]).norm());
      EXPECT_NEAR(copy.particles.position[c].y(), original.particles.position[k].y(), 1e-15);
    }
  // The copies' separations differ from the original's by the rounding of x + a lx only.
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(Tile, RefusesWhatItCannotCopy) {
  DemState s = overlapping_packing();
  EXPECT_THROW(tiled(s, 0), InputError);
  Stepper stepper(s, 1);
  stepper.run(5);  // contacts now carry tangential histories
  EXPECT_THROW(tiled(s, 2), InputError);
}

}  // namespace
}  // namespace gs::dem
