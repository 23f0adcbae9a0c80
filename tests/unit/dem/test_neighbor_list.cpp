// Cell grid and Verlet list against a brute-force O(n^2) pair search with periodic images.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <utility>

#include "core/rng.hpp"
#include "dem/neighbor/cell_grid.hpp"
#include "dem/neighbor/contact_candidates.hpp"
#include "dem/neighbor/neighbor_list.hpp"

namespace gs::dem {
namespace {

/// n beads of radius 0.3 or 0.4 mm placed at random (overlaps allowed: the list is geometric).
DemState random_beads(int n, double lx, double lz, double height, std::uint64_t seed) {
  DemState s;
  s.box = PeriodicBox(lx, lz);
  s.walls[bottom].y = 0;
  s.walls[top].y = height;
  const CounterRng rng(seed, 0);
  for (int k = 0; k < n; ++k) {
    const double r = rng.uniform(4 * k + 3) < 0.5 ? 3e-4 : 4e-4;
    s.particles.add(k, r, 2500,
                    Vec3(rng.uniform(4 * k) * lx, rng.uniform(4 * k + 1) * height,
                         rng.uniform(4 * k + 2) * lz));
  }
  return s;
}

std::set<std::pair<Index, Index>> brute_force_pairs(const DemState& s) {
  std::set<std::pair<Index, Index>> out;
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      // Nearest image by explicit search over the neighbouring boxes, not minimum_image().
      double best = 1e300;
      for (int ix = -1; ix <= 1; ++ix)
        for (int iz = -1; iz <= 1; ++iz) {
          const Vec3 d = p.position[i] - p.position[j] + Vec3(ix * s.box.lx(), 0, iz * s.box.lz());
          best = std::min(best, d.norm());
        }
      if (best < p.radius[i] + p.radius[j] + s.settings.skin) out.insert({Index(i), Index(j)});
    }
  return out;
}

std::set<std::pair<Index, Index>> listed_pairs(const DemState& s) {
  std::set<std::pair<Index, Index>> out;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) out.insert({s.pairs.i[k], s.pairs.j[k]});
  return out;
}

class NeighborList : public ::testing::TestWithParam<double> {};

TEST_P(NeighborList, EqualsBruteForcePairsWithPeriodicImages) {
  // Box from the smallest allowed (two interaction ranges, 2 cells) to several cells.
  const double lx = GetParam();
  DemState s = random_beads(400, lx, 0.8 * lx + 1e-3, 4e-3, 17);
  s.settings.skin = 1e-4;
  ASSERT_NO_THROW(check_box_fits(s));
  build_neighbor_list(s);
  const auto expected = brute_force_pairs(s);
  EXPECT_EQ(listed_pairs(s), expected);
  EXPECT_EQ(s.pairs.size(), expected.size()) << "duplicates in the list";
  std::size_t across_seam = 0;
  for (const auto& [i, j] : expected)
    across_seam += (s.particles.position[i] - s.particles.position[j]).norm() >
                   s.particles.radius[i] + s.particles.radius[j] + s.settings.skin;
  EXPECT_GT(across_seam, 0u) << "no pair through the periodic boundary was exercised";

  // Sorted by (i, j), CSR offsets and the incidence lists consistent.
  const PairContacts& pc = s.pairs;
  EXPECT_TRUE(std::is_sorted(pc.i.begin(), pc.i.end()));
  for (std::size_t k = 1; k < pc.size(); ++k) {
    if (pc.i[k] == pc.i[k - 1]) {
      EXPECT_LT(pc.j[k - 1], pc.j[k]);
    }
  }
  for (std::size_t b = 0; b < s.particles.size(); ++b)
    for (Index e = pc.first_of[b]; e < pc.first_of[b + 1]; ++e) EXPECT_EQ(pc.i[e], Index(b));

  // The thin list: exactly the listed pairs within r_i + r_j + contact_skin, with consistent
  // CSR and transpose, and image codes that give the minimum image.
  s.settings.contact_skin = 3e-5;
  ContactCandidates cand;
  build_contact_candidates(s, make_contact_constants(s.material), cand);
  std::size_t within = 0;
  for (std::size_t k = 0; k < pc.size(); ++k) {
    const Index i = pc.i[k], j = pc.j[k];
    const Real reach = s.particles.radius[i] + s.particles.radius[j] + s.settings.contact_skin;
    within += s.box.minimum_image(s.particles.position[i] - s.particles.position[j]).norm() < reach;
  }
  EXPECT_EQ(cand.size(), within);
  EXPECT_GT(cand.size(), 0u);
  for (std::size_t b = 0; b < s.particles.size(); ++b) {
    for (Index t = cand.first_of[b]; t < cand.first_of[b + 1]; ++t) {
      EXPECT_EQ(pc.i[cand.pair[t]], Index(b));
      EXPECT_EQ(pc.j[cand.pair[t]], cand.j[t]);
      const Vec3 d = s.particles.position[b] - s.particles.position[cand.j[t]] +
                     Vec3(cand.lanes.offset_x(t), 0, cand.lanes.offset_z(t));
      EXPECT_NEAR((d - s.box.minimum_image(d)).norm(), 0.0, 1e-15);
    }
    for (Index e = cand.as_j_start[b]; e < cand.as_j_start[b + 1]; ++e)
      EXPECT_EQ(cand.j[cand.as_j[e]], Index(b));
  }
  EXPECT_EQ(cand.as_j_start.back(), Index(cand.size()));
}

INSTANTIATE_TEST_SUITE_P(BoxSizes, NeighborList, ::testing::Values(1.85e-3, 2.5e-3, 6e-3));

TEST(NeighborListHistory, RebuildCarriesHistoryOfPersistingPairs) {
  DemState s = random_beads(300, 4e-3, 4e-3, 3e-3, 5);
  build_neighbor_list(s);
  ASSERT_GT(s.pairs.size(), 10u);
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    s.pairs.tangential_displacement[k] = Vec3(s.pairs.i[k], s.pairs.j[k], 1.0);
  // Move every bead a little (some pairs leave, some enter) and push one through the x seam.
  const CounterRng rng(9, 1);
  for (std::size_t k = 0; k < s.particles.size(); ++k)
    s.particles.position[k] += 2e-5 * Vec3(rng.uniform(3 * k) - 0.5, rng.uniform(3 * k + 1) - 0.5,
                                           rng.uniform(3 * k + 2) - 0.5);
  s.particles.position[0].x() = -1e-6;
  const auto before = listed_pairs(s);
  build_neighbor_list(s);
  EXPECT_EQ(s.particles.image[0].x(), -1);
  EXPECT_GE(s.particles.position[0].x(), 0.0);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const std::pair<Index, Index> key{s.pairs.i[k], s.pairs.j[k]};
    if (before.count(key)) {
      ++kept;
      EXPECT_EQ(s.pairs.tangential_displacement[k], Vec3(key.first, key.second, 1.0));
    } else {
      EXPECT_EQ(s.pairs.tangential_displacement[k], Vec3::Zero());
    }
  }
  EXPECT_GT(kept, 10u);
}

TEST(CellGrid, EveryBeadIsBinnedOnceAndNeighbourCellsAreDistinct) {
  DemState s = random_beads(200, 3e-3, 2e-3, 5e-3, 3);
  const CellGrid grid(s.box, s.particles.position, 8.3e-4);
  std::vector<int> seen(s.particles.size(), 0);
  for (std::size_t b = 0; b < s.particles.size(); ++b) {
    const int c = grid.cell_of(s.particles.position[b]);
    for (const Index* it = grid.begin(c); it != grid.end(c); ++it) ++seen[*it];
    const auto& nb = grid.neighbors_of(c);
    EXPECT_TRUE(std::is_sorted(nb.begin(), nb.end()));
    EXPECT_EQ(std::adjacent_find(nb.begin(), nb.end()), nb.end());
    EXPECT_NE(std::find(nb.begin(), nb.end(), c), nb.end());
  }
  // Each bead is found once through its own cell per bead of that cell.
  for (std::size_t b = 0; b < s.particles.size(); ++b) EXPECT_GE(seen[b], 1);
}

}  // namespace
}  // namespace gs::dem
