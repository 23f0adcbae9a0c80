#pragma once
// The simulation box: periodic in x and z with lengths lx, lz; y is bounded by the two walls.

#include <cmath>
#include <cstdint>

#include "core/types.hpp"

namespace gs::dem {

class PeriodicBox {
 public:
  PeriodicBox() : PeriodicBox(1e-2, 1e-2) {}
  PeriodicBox(Real lx, Real lz) : lx_(lx), lz_(lz), inv_lx_(1.0 / lx), inv_lz_(1.0 / lz) {}

  Real lx() const { return lx_; }  ///< [m]
  Real lz() const { return lz_; }  ///< [m]
  Real area() const { return lx_ * lz_; }

  /// Minimum-image separation. Valid while every interaction range is below half a box length,
  /// which the stepper checks at set-up.
  Vec3 minimum_image(Vec3 d) const {
    d.x() -= lx_ * std::nearbyint(d.x() * inv_lx_);
    d.z() -= lz_ * std::nearbyint(d.z() * inv_lz_);
    return d;
  }

  /// The periodic image, in box lengths (-1, 0 or 1), that makes d + (x lx, 0, z lz) the minimum
  /// image of the separation d = x_i - x_j (stable between rebuilds of a list, since beads move
  /// less than half a box in that time).
  struct Image {
    std::int8_t x, z;
  };
  Image image_of(const Vec3& d) const {
    return {static_cast<std::int8_t>(-std::nearbyint(d.x() * inv_lx_)),
            static_cast<std::int8_t>(-std::nearbyint(d.z() * inv_lz_))};
  }

  /// Number of box lengths to subtract to bring x into [0, lx) (same for z).
  int wrap_count_x(Real x) const { return static_cast<int>(std::floor(x * inv_lx_)); }
  int wrap_count_z(Real z) const { return static_cast<int>(std::floor(z * inv_lz_)); }

 private:
  Real lx_, lz_, inv_lx_, inv_lz_;
};

}  // namespace gs::dem
