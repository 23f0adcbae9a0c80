#include "dem/observe/observables.hpp"

#include <cmath>
#include <numbers>

#include "dem/contact/hertz_normal.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::dem {

EnergyBreakdown energy(const DemState& s) {
  const Particles& p = s.particles;
  const ContactConstants c = make_contact_constants(s.material);
  EnergyBreakdown e;
  for (std::size_t k = 0; k < p.size(); ++k) {
    e.translational += 0.5 * p.mass[k] * p.velocity[k].squaredNorm();
    e.rotational += 0.5 / p.inv_inertia[k] * p.angular_velocity[k].squaredNorm();
  }
  auto add_contact = [&](Real r_eff, Real overlap, const Vec3* xi) {
    e.normal_elastic += hertz_energy(c.effective_youngs, r_eff, overlap);
    const Real k_t = 8.0 * c.effective_shear * std::sqrt(r_eff * overlap);
    if (xi) e.tangential_elastic += 0.5 * k_t * xi->squaredNorm();
  };
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Index i = s.pairs.i[k], j = s.pairs.j[k];
    const Real overlap =
        p.radius[i] + p.radius[j] - s.box.minimum_image(p.position[i] - p.position[j]).norm();
    if (overlap > 0)
      add_contact(effective_radius(p.radius[i], p.radius[j]), overlap,
                  &s.pairs.tangential_displacement[k]);
  }
  for (int side = 0; side < 2; ++side)
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Real overlap =
          p.radius[k] - inward_normal_y(side) * (p.position[k].y() - s.walls[side].y);
      // Before the first run the wall histories do not exist yet: only the Hertz part counts.
      const auto& history = s.wall_contacts.tangential_displacement[side];
      if (overlap > 0) add_contact(p.radius[k], overlap, history.empty() ? nullptr : &history[k]);
    }
  return e;
}

BeadMask beads_in_layer(const DemState& s, Real y_low, Real y_high) {
  BeadMask mask(s.particles.size(), 0);
  for (std::size_t k = 0; k < mask.size(); ++k) {
    const Real y = s.particles.position[k].y();
    mask[k] = (y >= y_low && y < y_high) ? 1 : 0;
  }
  return mask;
}

namespace {

/// for_each_pair(f) calls f(i, j, status) for every bead pair that may touch.
template <class ForEachPair>
ContactCounts count_contacts_of(const DemState& s, const BeadMask* select,
                                ForEachPair&& for_each_pair) {
  const std::size_t n = s.particles.size();
  const BeadMask all(select ? 0 : n, 1);
  const BeadMask& selected = select ? *select : all;
  std::vector<Index> per_bead(n, 0);
  ContactCounts out;
  for_each_pair([&](Index i, Index j, ContactStatus status) {
    if (status == ContactStatus::open) return;
    ++per_bead[i];
    ++per_bead[j];
    if (!selected[i] && !selected[j]) return;
    ++out.pair_contacts;
    if (status == ContactStatus::slipping) ++out.pair_slipping;
    out.contact_ends += selected[i] + selected[j];
  });
  Index ends_non_rattler = 0, non_rattlers = 0;
  std::vector<Index> wall_per_bead(n, 0);
  for (int side = 0; side < 2; ++side) {
    if (s.wall_contacts.status[side].size() != n) continue;
    for (std::size_t k = 0; k < n; ++k) {
      const ContactStatus st = s.wall_contacts.status[side][k];
      if (st == ContactStatus::open) continue;
      ++wall_per_bead[k];
      if (!selected[k]) continue;
      ++out.wall_contacts;
      if (st == ContactStatus::slipping) ++out.wall_slipping;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!selected[k]) continue;
    ++out.beads;
    if (per_bead[k] + wall_per_bead[k] < 2) {
      ++out.rattlers;
    } else {
      ++non_rattlers;
      ends_non_rattler += per_bead[k];
    }
  }
  out.coordination_without_rattlers = non_rattlers ? Real(ends_non_rattler) / non_rattlers : 0;
  return out;
}

}  // namespace

ContactCounts count_contacts(const DemState& s, const BeadMask* select) {
  return count_contacts_of(s, select, [&](auto&& f) {
    for (std::size_t k = 0; k < s.pairs.size(); ++k)
      f(s.pairs.i[k], s.pairs.j[k], s.pairs.status[k]);
  });
}

ContactCounts count_contacts(const LiveState& live, const BeadMask* select) {
  return count_contacts_of(live.state(), select, [&](auto&& f) { live.for_each_pair(f); });
}

ContactCounts count_pair_contacts(const LiveState& live, const BeadMask& select) {
  ContactCounts out;
  for (const auto selected : select) out.beads += selected ? 1 : 0;
  // Without branches: whether a candidate touches and touches the selection is data the
  // predictor cannot learn (a sampler walks every candidate of the sample at each sample).
  Index contacts = 0, slipping = 0, ends = 0;
  live.for_each_pair([&](Index i, Index j, ContactStatus status) {
    const Index touching = Index(status != ContactStatus::open);
    const Index e = (Index(select[i] != 0) + Index(select[j] != 0)) * touching;
    const Index counted = Index(e != 0);
    contacts += counted;
    slipping += counted & Index(status == ContactStatus::slipping);
    ends += e;
  });
  out.pair_contacts = contacts;
  out.pair_slipping = slipping;
  out.contact_ends = ends;
  return out;
}

namespace {

/// Calls f(i, j, d, length, overlap) for every touching pair of the stored pair list: d the
/// minimum-image branch vector from j to i, length = |d|, overlap = r_i + r_j - |d| > 0.
template <class F>
void for_each_touching_pair(const DemState& s, F&& f) {
  const Particles& p = s.particles;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Index i = s.pairs.i[k], j = s.pairs.j[k];
    const Vec3 d = s.box.minimum_image(p.position[i] - p.position[j]);
    const Real length = d.norm();
    const Real overlap = p.radius[i] + p.radius[j] - length;
    if (overlap > 0) f(i, j, d, length, overlap);
  }
}

Real volume_between_walls(const DemState& s) {
  return s.box.area() * (s.walls[1].y - s.walls[0].y);
}

}  // namespace

Real packing_fraction(const DemState& s) {
  Real solid = 0;
  for (Real r : s.particles.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return solid / volume_between_walls(s);
}

Real affine_p_wave_modulus(const DemState& s) {
  const Particles& p = s.particles;
  const ContactConstants c = make_contact_constants(s.material);
  const bool friction = c.friction > 0;
  Real sum = 0;
  for_each_touching_pair(s, [&](Index i, Index j, const Vec3& d, Real length, Real overlap) {
    const Real root = std::sqrt(effective_radius(p.radius[i], p.radius[j]) * overlap);
    const Real k_n = 2.0 * c.effective_youngs * root;  // d F_n / d delta
    const Real k_t = friction ? 8.0 * c.effective_shear * root : 0.0;
    const Real ny2 = d.y() * d.y() / (length * length);
    sum += length * length * (k_n * ny2 * ny2 + k_t * (ny2 - ny2 * ny2));
  });
  return sum / volume_between_walls(s);
}

Real affine_uniaxial_modulus(const DemState& s) {
  const Particles& p = s.particles;
  const ContactConstants c = make_contact_constants(s.material);
  Real sum = 0;
  for_each_touching_pair(s, [&](Index i, Index j, const Vec3& d, Real length, Real overlap) {
    // Tangent Hertz stiffness dF/d delta = 2 Y* sqrt(R* delta); (b.y)^2 (n.y)^2 = d_y^4 / d^2.
    const Real stiffness =
        2 * c.effective_youngs * std::sqrt(effective_radius(p.radius[i], p.radius[j]) * overlap);
    sum += stiffness * std::pow(d.y(), 4) / (length * length);
  });
  return sum / volume_between_walls(s);
}

WallStresses wall_stresses(const DemState& s) {
  WallStresses w;
  for (int side = 0; side < 2; ++side) {
    w.normal[side] = wall_normal_stress(s.walls[side], side, s.box);
    w.shear[side] = wall_shear_stress(s.walls[side], s.box);
  }
  return w;
}

}  // namespace gs::dem
