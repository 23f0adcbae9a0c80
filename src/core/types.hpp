#pragma once
// Basic numeric types. All quantities are SI (m, kg, s, N, Pa, rad) unless a name says otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cstdint>

namespace gs {

using Real = double;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec3f = Eigen::Matrix<float, 3, 1>;  ///< for conservative bookkeeping only, never physics
using Index = std::int32_t;  // particle and contact indices; 2^31 particles is far beyond scope

}  // namespace gs
