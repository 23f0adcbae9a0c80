// Random sequential insertion (src/dem/build/random_packing).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "dem/build/random_packing.hpp"

namespace gs::dem {
namespace {

DemState empty_box() {
  DemState s;
  s.box = PeriodicBox(4e-3, 4e-3);
  s.walls[bottom].y = 0;
  s.walls[top].y = 6e-3;
  return s;
}

RandomPackingSpec small_spec(std::uint64_t seed) {
  RandomPackingSpec spec;
  spec.count = 150;
  spec.seed = seed;
  spec.y_low = 0;
  spec.y_high = 6e-3;
  return spec;
}

TEST(RandomPacking, CountsPerSizeFollowTheMassFraction) {
  RandomPackingSpec spec;  // paper: 4100 beads, r 0.3 / 0.4 mm, 60 % of the mass in small ones
  const std::int64_t n_s = small_bead_count(spec), n_l = spec.count - n_s;
  auto fraction = [&](double ns, double nl) {
    return ns * std::pow(3e-4, 3) / (ns * std::pow(3e-4, 3) + nl * std::pow(4e-4, 3));
  };
  EXPECT_NEAR(fraction(n_s, n_l), 0.6, 1e-4);
  // Nearest integer split: one bead more or less moves the fraction away from 0.6.
  EXPECT_LE(std::abs(fraction(n_s, n_l) - 0.6), std::abs(fraction(n_s + 1, n_l - 1) - 0.6));
  EXPECT_LE(std::abs(fraction(n_s, n_l) - 0.6), std::abs(fraction(n_s - 1, n_l + 1) - 0.6));
  spec.mass_fraction_small = 0;
  EXPECT_EQ(small_bead_count(spec), 0);
  spec.mass_fraction_small = 1;
  EXPECT_EQ(small_bead_count(spec), spec.count);
}

TEST(RandomPacking, NoOverlapsInsideTheSlabAndReportedCounts) {
  DemState s = empty_box();
  const RandomPackingSpec spec = small_spec(4);
  const RandomPackingReport rep = insert_random_packing(s, spec);
  const Particles& p = s.particles;
  ASSERT_EQ(p.size(), std::size_t(spec.count));
  EXPECT_EQ(rep.small, small_bead_count(spec));
  std::int64_t small = 0;
  double solid = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    small += p.radius[k] == spec.radius_small;
    solid += 4.0 / 3.0 * 3.14159265358979 * std::pow(p.radius[k], 3);
    EXPECT_GE(p.position[k].y() - p.radius[k], spec.y_low);
    EXPECT_LE(p.position[k].y() + p.radius[k], spec.y_high);
    EXPECT_GE(p.position[k].x(), 0.0);
    EXPECT_LT(p.position[k].x(), s.box.lx());
    EXPECT_EQ(p.id[k], std::int64_t(k));
    for (std::size_t j = 0; j < k; ++j) {
      const double d = s.box.minimum_image(p.position[k] - p.position[j]).norm();
      EXPECT_GE(d, p.radius[k] + p.radius[j]) << "beads " << j << " and " << k << " overlap";
    }
  }
  EXPECT_EQ(small, rep.small);
  EXPECT_NEAR(rep.packing_fraction, solid / (s.box.area() * 6e-3), 1e-12);
}

TEST(RandomPacking, ReproducibleForASeedAndDifferentForAnother) {
  DemState a = empty_box(), b = empty_box(), c = empty_box();
  insert_random_packing(a, small_spec(8));
  insert_random_packing(b, small_spec(8));
  insert_random_packing(c, small_spec(9));
  ASSERT_EQ(a.particles.size(), b.particles.size());
  EXPECT_EQ(std::memcmp(a.particles.position.data(), b.particles.position.data(),
                        a.particles.size() * sizeof(Vec3)),
            0);
  EXPECT_EQ(a.particles.radius, b.particles.radius);
  EXPECT_NE(a.particles.position[0], c.particles.position[0]);
}

TEST(RandomPacking, IdsContinueAfterExistingBeads) {
  DemState s = empty_box();
  s.particles.add(41, 3e-4, 2500, Vec3(1e-3, 1e-3, 1e-3));
  RandomPackingSpec spec = small_spec(2);
  spec.count = 10;
  insert_random_packing(s, spec);
  EXPECT_EQ(s.particles.size(), 11u);
  EXPECT_EQ(s.particles.id[1], 42);
  for (std::size_t k = 1; k < s.particles.size(); ++k)
    EXPECT_GE(s.box.minimum_image(s.particles.position[k] - s.particles.position[0]).norm(),
              3e-4 + s.particles.radius[k]);
}

TEST(RandomPacking, RejectsImpossibleRequests) {
  DemState s = empty_box();
  RandomPackingSpec spec = small_spec(1);
  spec.mass_fraction_small = 1.5;
  EXPECT_THROW(insert_random_packing(s, spec), InputError);
  spec = small_spec(1);
  spec.y_high = 5e-4;  // thinner than a large bead
  EXPECT_THROW(insert_random_packing(s, spec), InputError);
  spec = small_spec(1);
  spec.count = 2000;  // far beyond the random insertion limit of the slab
  spec.max_attempts_per_bead = 200;
  EXPECT_THROW(insert_random_packing(s, spec), InputError);
}

}  // namespace
}  // namespace gs::dem
