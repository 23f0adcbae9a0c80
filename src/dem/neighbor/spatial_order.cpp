#include "dem/neighbor/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dem/neighbor/neighbor_list.hpp"
#include "dem/state/pair_history.hpp"

namespace gs::dem {

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<Index>& order) {
  if (v.size() != order.size()) return;  // an array not sized per bead (e.g. empty) is left as is
  std::vector<T> out(v.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

Real wrapped(Real x, Real length) {
  const Real w = x - length * std::floor(x / length);
  return w < length ? w : 0;  // floor rounding can land exactly on length
}

}  // namespace

std::vector<Index> cell_order(const DemState& s) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index(0));
  if (n == 0) return order;
  const Real cell = interaction_range(s);
  Real y_min = p.position[0].y();
  for (const Vec3& x : p.position) y_min = std::min(y_min, x.y());
  const auto cells = [cell](Real length) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(length / cell));
  };
  const std::int64_t nx = cells(s.box.lx()), nz = cells(s.box.lz());
  std::vector<std::int64_t> key(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = p.position[k];
    const std::int64_t cx =
        std::min(nx - 1, static_cast<std::int64_t>(wrapped(x.x(), s.box.lx()) / s.box.lx() * nx));
    const std::int64_t cz =
        std::min(nz - 1, static_cast<std::int64_t>(wrapped(x.z(), s.box.lz()) / s.box.lz() * nz));
    const std::int64_t cy = static_cast<std::int64_t>((x.y() - y_min) / cell);
    key[k] = (cy * nz + cz) * nx + cx;
  }
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return key[a] < key[b]; });
  return order;
}

void permute_beads(DemState& s, const std::vector<Index>& order) {
  Particles& p = s.particles;
  const std::size_t n = p.size();
  std::vector<Index> new_slot(n);
  for (std::size_t k = 0; k < n; ++k) new_slot[order[k]] = Index(k);

  permute(p.id, order);
  permute(p.position, order);
  permute(p.image, order);
  permute(p.velocity, order);
  permute(p.angular_velocity, order);
  permute(p.force, order);
  permute(p.torque, order);
  permute(p.radius, order);
  permute(p.mass, order);
  permute(p.inv_mass, order);
  permute(p.inv_inertia, order);
  permute(s.loads.external_force, order);
  permute(s.loads.zeroed_force_axes, order);
  for (int side = 0; side < 2; ++side) {
    permute(s.wall_contacts.tangential_displacement[side], order);
    permute(s.wall_contacts.status[side], order);
  }

  // Pairs in the new slots, (i < j) and sorted, so the next list build can carry their history.
  std::vector<PairHistory> entries;
  entries.reserve(s.pairs.size());
  for (std::size_t k = 0; k < s.pairs.size(); ++k)
    entries.push_back({new_slot[s.pairs.i[k]], new_slot[s.pairs.j[k]],
                       s.pairs.tangential_displacement[k], s.pairs.status[k]});
  set_pair_history(s, std::move(entries));
  permute(s.position_at_build, order);
  s.list_valid = false;
}

void sort_beads_by_cell(DemState& s) {
  permute_beads(s, cell_order(s));
}

}  // namespace gs::dem
