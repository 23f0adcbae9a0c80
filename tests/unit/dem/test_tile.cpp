// Tiling a periodic packing (src/dem/build/tile): every copy of a bead feels the force and
// torque of the original, since the copies see the same neighbours at the same separations.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "dem/build/tile.hpp"
#include "dem/stepper.hpp"
#include "packing_fixture.hpp"

namespace gs::dem {
namespace {

using testing::overlapping_packing;

TEST(Tile, EveryCopyFeelsTheOriginalsForces) {
  DemState original = overlapping_packing();
  // Fewer copies in z than in x: the images must cover the box without mixing the two counts up.
  DemState copy = tiled(original, 3, 2);
  ASSERT_EQ(copy.particles.size(), 6 * original.particles.size());
  EXPECT_DOUBLE_EQ(copy.box.lx(), 3 * original.box.lx());
  EXPECT_DOUBLE_EQ(copy.box.lz(), 2 * original.box.lz());

  // Image (a, b), numbered a-major after the originals, sits a box lengths on in x and b in z.
  {
    const Real lx = original.box.lx(), lz = original.box.lz();
    const std::size_t n = original.particles.size();
    for (std::size_t image = 0; image < 6; ++image)
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3& x = original.particles.position[k];
        const Vec3& y = copy.particles.position[image * n + k];
        const Real a = Real(image / 2), b = Real(image % 2);
        EXPECT_NEAR(y.x(), x.x() - lx * std::floor(x.x() / lx) + a * lx, 1e-15);
        EXPECT_NEAR(y.z(), x.z() - lz * std::floor(x.z() / lz) + b * lz, 1e-15);
      }
  }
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
    for (std::int64_t image = 0; image < 6; ++image) {
      const std::size_t c = slot.at(original.particles.id[k] + image * max_id);
      worst = std::max(worst, (copy.particles.force[c] - original.particles.force[k]).norm());
      EXPECT_NEAR(copy.particles.position[c].y(), original.particles.position[k].y(), 1e-15);
    }
  // The copies' separations differ from the original's by the rounding of x + a lx only.
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(Tile, RefusesWhatItCannotCopy) {
  DemState s = overlapping_packing();
  EXPECT_THROW(tiled(s, 0, 1), InputError);
  EXPECT_THROW(tiled(s, 1, 0), InputError);
  Stepper stepper(s, 1);
  stepper.run(5);  // contacts now carry tangential histories
  EXPECT_THROW(tiled(s, 2, 2), InputError);
}

}  // namespace
}  // namespace gs::dem
