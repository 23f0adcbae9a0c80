#pragma once
// Stages 5-6: quasi-static compression and shear cycles (paper, "Tests under quasistatic
// compression and shear").

#include <nlohmann/json.hpp>

#include <vector>

#include "dem/state/dem_state.hpp"
#include "protocols/preparation.hpp"

namespace gs::protocols {

/// A triangle cycle of the top wall: one leg at +-v_lid for leg_time, back for 2 leg_time, forward
/// for leg_time. The paper uses v_lid = 1e-7 m/s and leg_time = 0.2 s (strain amplitude ~2e-6 for
/// l_y = 1.2e-2 m), i.e. 1e7 steps per cycle. The default rule keeps the paper's strain amplitude
/// and shortens the legs to `transit_times` wave transit times l_y / c, with c estimated from the
/// affine (Voigt) uniaxial stiffness of the contact network (an upper bound of the true modulus,
/// hence a lower bound of the transit time); the inertial number I = 2 (v_lid / l_y) r_min /
/// sqrt(sigma / rho_pack) is reported and must stay below 1e-3.
struct CycleParams {
  bool paper_rate = false;         ///< true: v_lid and leg_time as given; false: default rule
  Real lid_speed = 1e-7;           ///< v_lid [m/s] (paper_rate)
  Real leg_time = 0.2;             ///< Delta t_compr [s] (paper_rate)
  Real strain_amplitude = 1.6e-6;  ///< default rule: v_lid leg_time / l_y
  Real transit_times = 20;         ///< default rule: leg_time = transit_times * l_y / c
  int samples_per_leg = 50;        ///< records per leg
  ServoSettings servo;             ///< unused: both walls are position-controlled
};

struct CycleSeries {
  std::string kind;                        ///< "compression" or "shear"
  Real lid_speed = 0, leg_time = 0;        ///< what was run
  Real reference_height = 0;               ///< l_y^0 [m]
  Real inertial_number = 0;                ///< of the chosen rate
  Real wave_speed_estimate = 0;            ///< c used by the default rule [m/s]
  std::vector<Real> time, strain, stress;  ///< [s], [-], [Pa] (sigma_yy or sigma_yx)
  StageReport report;
  nlohmann::json to_json() const;
};

/// Compression: bottom fixed, top wall moves down then up then down; sigma_yy on the top wall
/// (compressive positive), eps_yy = (l_y - l_y0)/l_y0 as the paper defines it (negative in
/// compression), so d sigma / d eps < 0: negate the strain before analysis::fit_cycle, which wants
/// both positive in compression.
CycleSeries run_compression_cycle(dem::DemState& state, const CycleParams& params,
                                  StageContext& context);
/// Shear: walls fixed in y, top wall moves along x; sigma_yx = shear stress the lid applies
/// (minus the x force the beads exert on it, per area), eps_yx = (x_lid - x_lid0)/l_y0.
CycleSeries run_shear_cycle(dem::DemState& state, const CycleParams& params, StageContext& context);

}  // namespace gs::protocols
