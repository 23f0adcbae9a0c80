#include "dem/build/tile.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace gs::dem {

namespace {

bool carries_history(const DemState& s) {
  const auto nonzero = [](const Vec3& xi) { return !xi.isZero(0.0); };
  if (std::any_of(s.pairs.tangential_displacement.begin(), s.pairs.tangential_displacement.end(),
                  nonzero))
    return true;
  for (const auto& side : s.wall_contacts.tangential_displacement)
    if (std::any_of(side.begin(), side.end(), nonzero)) return true;
  return false;
}

}  // namespace

DemState tiled(const DemState& state, int copies_x, int copies_z) {
  if (copies_x < 1 || copies_z < 1)
    throw InputError(
        msg("tiling needs at least 1 copy per side, not ", copies_x, " x ", copies_z, " copies"));
  if (carries_history(state))
    throw InputError(
        "the state carries tangential contact histories, which tiling cannot copy: tile a "
        "scene without contacts (a packing file), then let it settle");
  if (!state.loads.empty())
    throw InputError("the state carries external forces or force constraints: tiling drops them");
  DemState out;
  out.material = state.material;
  out.settings = state.settings;
  out.walls = state.walls;
  out.time = state.time;
  out.step = state.step;
  const Real lx = state.box.lx(), lz = state.box.lz();
  out.box = PeriodicBox(copies_x * lx, copies_z * lz);
  const Particles& p = state.particles;
  Particles& q = out.particles;
  const std::int64_t max_id = p.size() == 0 ? 0 : *std::max_element(p.id.begin(), p.id.end()) + 1;
  std::int64_t image = 0;
  for (int a = 0; a < copies_x; ++a)
    for (int b = 0; b < copies_z; ++b, ++image) {
      // Unwrapped positions, shifted into the new box: the copies must tile it without gaps.
      const Vec3 shift(a * lx, 0, b * lz);
      for (std::size_t k = 0; k < p.size(); ++k) {
        Vec3 x = p.position[k];
        x.x() -= lx * std::floor(x.x() / lx);
        x.z() -= lz * std::floor(x.z() / lz);
        q.id.push_back(p.id[k] + image * max_id);
        q.position.push_back(x + shift);
        q.image.push_back(Vec3i::Zero());
        q.velocity.push_back(p.velocity[k]);
        q.angular_velocity.push_back(p.angular_velocity[k]);
        q.force.push_back(Vec3::Zero());
        q.torque.push_back(Vec3::Zero());
        q.radius.push_back(p.radius[k]);
        q.mass.push_back(p.mass[k]);
        q.inv_mass.push_back(p.inv_mass[k]);
        q.inv_inertia.push_back(p.inv_inertia[k]);
      }
    }
  out.forces_valid = false;
  return out;
}

}  // namespace gs::dem
