#include "dem/build/random_packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace gs::dem {

std::int64_t small_bead_count(const RandomPackingSpec& spec) {
  const Real f = spec.mass_fraction_small;
  if (f >= 1) return spec.count;
  if (f <= 0) return 0;
  const Real ratio = f / (1 - f) * std::pow(spec.radius_large / spec.radius_small, 3);
  return std::llround(spec.count * ratio / (1 + ratio));
}

Real solid_volume(const RandomPackingSpec& spec) {
  const Real n_small = Real(small_bead_count(spec));
  return 4.0 / 3.0 * std::numbers::pi *
         (n_small * std::pow(spec.radius_small, 3) +
          (Real(spec.count) - n_small) * std::pow(spec.radius_large, 3));
}

namespace {

/// Hash grid of accepted beads for overlap queries (cells of the largest diameter).
class InsertionGrid {
 public:
  InsertionGrid(const PeriodicBox& box, Real cell) : box_(box), cell_(cell) {
    nx_ = std::max(1, int(box.lx() / cell));
    nz_ = std::max(1, int(box.lz() / cell));
  }
  std::int64_t key(int cx, int cy, int cz) const {
    return (std::int64_t(cy) * nx_ + ((cx % nx_) + nx_) % nx_) * nz_ + ((cz % nz_) + nz_) % nz_;
  }
  void cell_of(const Vec3& x, int& cx, int& cy, int& cz) const {
    cx = int(x.x() / box_.lx() * nx_);
    cz = int(x.z() / box_.lz() * nz_);
    cy = int(std::floor(x.y() / cell_));
  }
  void add(std::size_t slot, const Vec3& x) {
    int cx, cy, cz;
    cell_of(x, cx, cy, cz);
    cells_[key(cx, cy, cz)].push_back(slot);
  }
  bool overlaps(const Vec3& x, Real r, const Particles& p) const {
    int cx, cy, cz;
    cell_of(x, cx, cy, cz);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if ((nx_ < 3 && dx == 1) || (nz_ < 3 && dz == 1)) continue;  // same cell twice
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (std::size_t s : it->second) {
            const Real reach = r + p.radius[s];
            if (box_.minimum_image(x - p.position[s]).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  const PeriodicBox& box_;
  Real cell_;
  int nx_, nz_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

RandomPackingReport insert_random_packing(DemState& state, const RandomPackingSpec& spec) {
  if (spec.count < 0) throw InputError(msg("count = ", spec.count, ": expected at least 0"));
  if (!(spec.radius_small > 0) || !(spec.radius_large > 0))
    throw InputError(
        msg("radii ", spec.radius_small, ", ", spec.radius_large, " m: expected positive radii"));
  if (spec.mass_fraction_small < 0 || spec.mass_fraction_small > 1)
    throw InputError(
        msg("mass_fraction_small = ", spec.mass_fraction_small, ": expected a fraction in [0, 1]"));
  const Real r_max = std::max(spec.radius_small, spec.radius_large);
  if (spec.y_high - spec.y_low <= 2 * r_max)
    throw InputError(msg("insertion slab [", spec.y_low, ", ", spec.y_high,
                         "] m is thinner than the largest bead's diameter ", 2 * r_max, " m"));
  RandomPackingReport report;
  report.small = small_bead_count(spec);
  report.large = spec.count - report.small;

  // Large beads first: random insertion reaches a denser packing that way.
  std::vector<Real> radii(report.large, spec.radius_large);
  radii.insert(radii.end(), report.small, spec.radius_small);

  Particles& p = state.particles;
  std::int64_t next_id = p.id.empty() ? 0 : *std::max_element(p.id.begin(), p.id.end()) + 1;
  InsertionGrid grid(state.box, 2 * r_max);
  for (std::size_t s = 0; s < p.size(); ++s) grid.add(s, p.position[s]);
  CounterRng rng(spec.seed, 2);
  Real solid = 0;
  for (std::size_t b = 0; b < radii.size(); ++b) {
    const Real r = radii[b];
    bool placed = false;
    for (std::int64_t attempt = 0; attempt < spec.max_attempts_per_bead && !placed; ++attempt) {
      const Vec3 x(rng.next() * state.box.lx(),
                   spec.y_low + r + rng.next() * (spec.y_high - spec.y_low - 2 * r),
                   rng.next() * state.box.lz());
      if (grid.overlaps(x, r, p)) continue;
      grid.add(p.add(next_id++, r, state.material.density, x), x);
      solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
      placed = true;
    }
    if (!placed)
      throw InputError(msg("random packing: bead ", b + 1, " of ", radii.size(), " (radius ", r,
                           " m) found no free place after ", spec.max_attempts_per_bead,
                           " attempts; the slab reached a packing fraction of ",
                           solid / (state.box.area() * (spec.y_high - spec.y_low)),
                           ", near the random insertion limit: use a taller slab or fewer beads"));
  }
  report.packing_fraction = solid / (state.box.area() * (spec.y_high - spec.y_low));
  state.list_valid = false;
  state.forces_valid = false;
  return report;
}

}  // namespace gs::dem
