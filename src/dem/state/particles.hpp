#pragma once
// Field-wise particle storage: one contiguous array per quantity, indexed by particle slot.

#include <cstdint>
#include <numbers>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

using Vec3i = Eigen::Matrix<std::int32_t, 3, 1>;

struct Particles {
  std::vector<std::int64_t> id;        ///< user-facing id, stable across reorderings
  std::vector<Vec3> position;          ///< centre [m]; x, z wrapped into [0, L) at rebuilds
  std::vector<Vec3i> image;            ///< periodic image counts, position + image*L unwraps
  std::vector<Vec3> velocity;          ///< [m/s]
  std::vector<Vec3> angular_velocity;  ///< [rad/s]
  std::vector<Vec3> force;             ///< total force of the last evaluation [N]
  std::vector<Vec3> torque;            ///< total torque of the last evaluation [N m]
  std::vector<Real> radius;            ///< [m]
  std::vector<Real> mass;              ///< [kg]
  std::vector<Real> inv_mass;          ///< [1/kg]
  std::vector<Real> inv_inertia;       ///< 1/I with I = 2/5 m r^2 (solid sphere) [1/(kg m^2)]

  std::size_t size() const { return position.size(); }

  /// Appends a solid sphere of the given density; returns its slot.
  std::size_t add(std::int64_t particle_id, Real r, Real density, const Vec3& x,
                  const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero()) {
    const Real m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    id.push_back(particle_id);
    position.push_back(x);
    image.push_back(Vec3i::Zero());
    velocity.push_back(v);
    angular_velocity.push_back(w);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(1.0 / (0.4 * m * r * r));
    return size() - 1;
  }
};

}  // namespace gs::dem
