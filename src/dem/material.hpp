#pragma once
// Bead material and the derived contact constants, following LIGGGHTS 3.x (the paper's code).

#include <cmath>
#include <numbers>

#include "core/types.hpp"

namespace gs::dem {

/// Grain material. Defaults are the paper's glass beads (Lemrich et al., "Numerical model").
///
/// Collision damping: the user-facing parameter is the restitution coefficient e, because it is
/// what an impact test measures and what LIGGGHTS takes as input. The paper states the loss
/// coefficient beta = ln(e)/sqrt(ln^2(e) + pi^2) = 0.0163 (as a magnitude); inverting,
/// e = exp(-pi beta / sqrt(1 - beta^2)) = 0.9500746 for beta = 0.0163, which is our default.
struct Material {
  Real youngs_modulus = 65e9;       ///< Y_g [Pa]
  Real poisson_ratio = 0.25;        ///< nu_g [-]
  Real density = 2500.0;            ///< rho_0 [kg/m^3]
  Real friction = 0.22;             ///< mu_s, Coulomb coefficient [-]
  Real rolling_friction = 0.01;     ///< mu_r, constant directional torque coefficient [-]
  Real restitution = 0.9500746065;  ///< e [-], from beta = 0.0163 (see above)
  Real air_damping = 1e-7;          ///< gamma_a, force -gamma_a v on every bead [kg/s]
};

/// Calls f(name, member) for every stored member of the material, under the name every format
/// uses for it (scene and workflow JSON, checkpoint attributes, cache keys), so that a writer and
/// its reader walk the same list. `M` is Material or const Material.
template <class M, class F>
void material_fields(M& m, F&& f) {
  f("youngs_modulus", m.youngs_modulus);
  f("poisson_ratio", m.poisson_ratio);
  f("density", m.density);
  f("friction", m.friction);
  f("rolling_friction", m.rolling_friction);
  f("restitution", m.restitution);
  f("air_damping", m.air_damping);
}

/// beta = ln e / sqrt(ln^2 e + pi^2) (paper, after Eq. 5); negative for e < 1, 0 for e = 1.
inline Real damping_beta(Real restitution) {
  const Real log_e = std::log(restitution);
  return log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
}

/// Inverse of damping_beta for a loss coefficient given as a magnitude |beta| < 1.
inline Real restitution_from_beta(Real beta_magnitude) {
  return std::exp(-std::numbers::pi * beta_magnitude /
                  std::sqrt(1.0 - beta_magnitude * beta_magnitude));
}

/// Constants shared by every contact of one material pair (bead-bead and bead-wall alike, since
/// the walls are made of the bead material, as in the paper's LIGGGHTS runs).
struct ContactConstants {
  Real effective_youngs = 0;  ///< Y* = 1/((1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j) [Pa]
  Real effective_shear = 0;   ///< G* = 1/(2(2-nu_i)(1+nu_i)/Y_i + 2(2-nu_j)(1+nu_j)/Y_j) [Pa]
  Real damping_factor = 0;    ///< -2 sqrt(5/6) beta >= 0 [-]
  Real friction = 0;          ///< mu_s [-]
  Real rolling_friction = 0;  ///< mu_r [-]
  Real air_damping = 0;       ///< gamma_a [kg/s]
  /// k_t / k_n = 8 G* / (4/3 Y*) = 6 G*/Y*: both stiffnesses share sqrt(R* delta).
  Real shear_to_normal = 0;
  /// gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(4 G*/Y*).
  Real tangential_damping_ratio = 0;
};

inline ContactConstants make_contact_constants(const Material& m) {
  ContactConstants c;
  const Real y = m.youngs_modulus, nu = m.poisson_ratio;
  c.effective_youngs = 1.0 / (2.0 * (1.0 - nu * nu) / y);
  c.effective_shear = 1.0 / (2.0 * 2.0 * (2.0 - nu) * (1.0 + nu) / y);
  c.damping_factor = -2.0 * std::sqrt(5.0 / 6.0) * damping_beta(m.restitution);
  c.friction = m.friction;
  c.rolling_friction = m.rolling_friction;
  c.air_damping = m.air_damping;
  c.shear_to_normal = 6.0 * c.effective_shear / c.effective_youngs;
  c.tangential_damping_ratio = std::sqrt(4.0 * c.effective_shear / c.effective_youngs);
  return c;
}

}  // namespace gs::dem
