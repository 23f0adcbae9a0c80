// Reordering bead slots (dem/neighbor/spatial_order.hpp) is a relabelling, not a change of the
// physics: on a compressed frictional packing with live tangential histories, the state reordered
// (every pair's i and j swapped) then stepped equals the state stepped as it was, bead by bead
// through the ids, up to the rounding of a different summation order.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

#include "dem/neighbor/neighbor_list.hpp"
#include "dem/neighbor/spatial_order.hpp"
#include "dem/stepper.hpp"
#include "support/packing_rig.hpp"
#include "support/report.hpp"

namespace gs::validation {
namespace {

std::map<std::int64_t, std::size_t> slot_of_id(const dem::Particles& p) {
  std::map<std::int64_t, std::size_t> out;
  for (std::size_t k = 0; k < p.size(); ++k) out[p.id[k]] = k;
  return out;
}

class BeadOrder : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PackingRecipe recipe;
    recipe.count = 60;
    recipe.lx = recipe.lz = 2.2e-3;
    recipe.compression_steps = 60000;
    packing_ = std::make_unique<dem::DemState>(compressed_packing(recipe));
    // A little shear motion so that the tangential springs are loaded.
    for (auto& v : packing_->particles.velocity) v.x() += 1e-3;
  }
  static void TearDownTestSuite() { packing_.reset(); }
  static std::unique_ptr<dem::DemState> packing_;
};
std::unique_ptr<dem::DemState> BeadOrder::packing_;

TEST_F(BeadOrder, ReversedSlotsCarryHistoriesWithTheSignRule) {
  dem::DemState a = *packing_;
  dem::Stepper(a, 1).run(500);
  dem::DemState b = a;
  const std::size_t n = b.particles.size();
  std::vector<Index> reversed(n);
  std::iota(reversed.rbegin(), reversed.rend(), Index(0));
  dem::permute_beads(b, reversed);
  dem::build_neighbor_list(b);  // what the next run does; carries the remapped histories

  std::size_t loaded = 0;
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    const Vec3& xi = a.pairs.tangential_displacement[k];
    if (xi.isZero()) continue;
    ++loaded;
    // Old (i < j) is new (n-1-j < n-1-i): swapped, so the history is negated.
    const Index i = Index(n - 1) - a.pairs.j[k], j = Index(n - 1) - a.pairs.i[k];
    bool found = false;
    for (Index q = b.pairs.first_of[i]; q < b.pairs.first_of[i + 1]; ++q)
      if (b.pairs.j[q] == j) {
        found = true;
        EXPECT_EQ(b.pairs.tangential_displacement[q], -xi);
        EXPECT_EQ(b.pairs.status[q], a.pairs.status[k]);
      }
    EXPECT_TRUE(found) << "pair " << a.pairs.i[k] << "-" << a.pairs.j[k];
  }
  EXPECT_GT(loaded, 40u);  // the test needs loaded springs to mean anything
  report("bead_order_loaded_springs", double(loaded));
}

TEST_F(BeadOrder, ReorderedStateStepsLikeTheOriginal) {
  dem::DemState a = *packing_;
  dem::DemState b = *packing_;
  dem::sort_beads_by_cell(b);
  dem::Stepper(a, 1).run(3000);
  dem::Stepper(b, 1).run(3000);
  const auto slot_b = slot_of_id(b.particles);
  double max_dx = 0, max_df = 0, f_scale = 0;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    const std::size_t q = slot_b.at(a.particles.id[k]);
    max_dx = std::max(max_dx, (a.particles.position[k] - b.particles.position[q]).norm());
    max_df = std::max(max_df, (a.particles.force[k] - b.particles.force[q]).norm());
    f_scale = std::max(f_scale, a.particles.force[k].norm());
  }
  report("bead_order_max_position_difference_m", max_dx);
  report("bead_order_max_force_difference_rel", max_df / f_scale);
  // Rounding only: positions agree far below a nanometre, forces to 1e-6 of the largest.
  EXPECT_LT(max_dx, 1e-12);
  EXPECT_LT(max_df, 1e-6 * f_scale);
  EXPECT_NEAR(a.walls[dem::top].y, b.walls[dem::top].y, 1e-15);
}

TEST_F(BeadOrder, CellOrderIsLayeredInY) {
  dem::DemState s = *packing_;
  dem::sort_beads_by_cell(s);
  const Real cell = dem::interaction_range(s);
  Real y_min = s.particles.position[0].y();
  for (const Vec3& x : s.particles.position) y_min = std::min(y_min, x.y());
  for (std::size_t k = 1; k < s.particles.size(); ++k)
    EXPECT_LE(std::floor((s.particles.position[k - 1].y() - y_min) / cell),
              std::floor((s.particles.position[k].y() - y_min) / cell));
}

}  // namespace
}  // namespace gs::validation
