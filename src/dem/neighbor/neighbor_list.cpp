#include "dem/neighbor/neighbor_list.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dem/neighbor/cell_grid.hpp"

namespace gs::dem {

namespace {

constexpr Index kBuildBlock =
    256;  // beads per build task; fixed, so the output never depends on it

void wrap_into_box(DemState& s) {
  Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int wx = s.box.wrap_count_x(p.position[k].x());
    const int wz = s.box.wrap_count_z(p.position[k].z());
    if (wx != 0) {
      p.position[k].x() -= wx * s.box.lx();
      p.image[k].x() += wx;
    }
    if (wz != 0) {
      p.position[k].z() -= wz * s.box.lz();
      p.image[k].z() += wz;
    }
  }
}

/// Copies history from the previous list: pairs are sorted by (i, j), so the old partners of i
/// form a sorted range searched by bisection.
void carry_history(const PairContacts& old_pairs, PairContacts& pairs, std::size_t n) {
  const bool had_list = old_pairs.first_of.size() == n + 1;
  pairs.tangential_displacement.assign(pairs.size(), Vec3::Zero());
  pairs.status.assign(pairs.size(), ContactStatus::open);
  if (!had_list) return;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kBuildBlock), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Index* old_begin = old_pairs.j.data() + old_pairs.first_of[i];
      const Index* old_end = old_pairs.j.data() + old_pairs.first_of[i + 1];
      for (Index k = pairs.first_of[i]; k < pairs.first_of[i + 1]; ++k) {
        const Index* hit = std::lower_bound(old_begin, old_end, pairs.j[k]);
        if (hit != old_end && *hit == pairs.j[k]) {
          const std::size_t old_k = static_cast<std::size_t>(hit - old_pairs.j.data());
          pairs.tangential_displacement[k] = old_pairs.tangential_displacement[old_k];
          pairs.status[k] = old_pairs.status[old_k];
        }
      }
    }
  });
}

}  // namespace

Real interaction_range(const DemState& s) {
  Real r_max = 0;
  for (Real r : s.particles.radius) r_max = std::max(r_max, r);
  return 2 * r_max + s.settings.skin;
}

void check_box_fits(const DemState& s) {
  const Real range = interaction_range(s);
  if (s.box.lx() < 2 * range || s.box.lz() < 2 * range)
    throw InputError(msg("box: lx = ", s.box.lx(), " m and lz = ", s.box.lz(),
                         " m must both be at least twice the interaction range 2 r_max + skin = ",
                         range, " m, so that each pair has one nearest periodic image"));
}

void build_neighbor_list(DemState& s) {
  const std::size_t n = s.particles.size();
  wrap_into_box(s);
  const std::vector<Vec3>& x = s.particles.position;
  const std::vector<Real>& radius = s.particles.radius;
  const Real skin = s.settings.skin;
  const CellGrid grid(s.box, x, interaction_range(s));

  // Each block of beads finds its partners j > i independently; blocks are then concatenated in
  // order, which yields the list sorted by (i, j) for any scheduling.
  const std::size_t blocks = (n + kBuildBlock - 1) / kBuildBlock;
  std::vector<std::vector<Index>> block_j(blocks);
  std::vector<Index> count(n, 0);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    std::vector<Index>& out = block_j[b];
    std::vector<Index> partners;
    const std::size_t end = std::min(n, (b + 1) * kBuildBlock);
    for (std::size_t i = b * kBuildBlock; i < end; ++i) {
      partners.clear();
      for (int c : grid.neighbors_of(grid.cell_of(x[i]))) {
        for (const Index* it = grid.begin(c); it != grid.end(c); ++it) {
          const Index j = *it;
          if (j <= Index(i)) continue;
          const Real cut = radius[i] + radius[j] + skin;
          if (s.box.minimum_image(x[i] - x[j]).squaredNorm() < cut * cut) partners.push_back(j);
        }
      }
      std::sort(partners.begin(), partners.end());
      count[i] = Index(partners.size());
      out.insert(out.end(), partners.begin(), partners.end());
    }
  });

  PairContacts old_pairs = std::move(s.pairs);
  PairContacts& pairs = s.pairs;
  pairs = PairContacts{};
  pairs.first_of.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) pairs.first_of[i + 1] = pairs.first_of[i] + count[i];
  pairs.j.reserve(pairs.first_of[n]);
  for (const auto& b : block_j) pairs.j.insert(pairs.j.end(), b.begin(), b.end());
  pairs.i.resize(pairs.j.size());
  for (std::size_t i = 0; i < n; ++i)
    std::fill(pairs.i.begin() + pairs.first_of[i], pairs.i.begin() + pairs.first_of[i + 1],
              Index(i));

  carry_history(old_pairs, pairs, n);

  s.position_at_build = x;
  s.list_valid = true;
  ++s.rebuild_count;
}

}  // namespace gs::dem
