#pragma once
// Stage 7: the AC-drive frequency step and sweep (paper, "Tests under compressional vibration",
// "Slipping contact ratio and coordination number").

#include <nlohmann/json.hpp>

#include <vector>

#include "dem/state/dem_state.hpp"
#include "protocols/preparation.hpp"

namespace gs::protocols {

struct ProbeLayout {
  Real layer_bottom = 0.2;        ///< probe layer from 0.2 l_y ...
  Real layer_top = 0.4;           ///< ... to 0.4 l_y (paper)
  Real section_thickness = 7e-4;  ///< thickness of the tagged sections at both layer ends [m]
  int slabs = 10;                 ///< horizontal slabs across the sample (mode shapes)
};

struct AcStepParams {
  Real stress = 1e5;            ///< bottom wall servo target [Pa]
  Real omega = 1e5;             ///< drive angular frequency [rad/s]
  Real amplitude = 1e-7;        ///< A_drive [m]
  int periods = 100;            ///< N (paper)
  int averaging_periods = 60;   ///< N' (paper); the analysis uses the last N' periods
  int samples_per_period = 50;  ///< (paper)
  ProbeLayout probe;
  /// The bottom servo must only hold the mean stress. A servo wall moves at v = k_p v_max
  /// (delta sigma / sigma_t), i.e. it is a dashpot of impedance sigma_t / (k_p v_max); with the
  /// preparation's k_p = 0.02, v_max = 6 m/s that is ~8e5 Pa s/m at 100 kPa, close to the
  /// packing's rho c ~ 7e5 Pa s/m: the wall would absorb the waves and no resonance would form.
  /// k_p = 3e-4 puts the servo's corner frequency (M k_p v_max / (l_y sigma_t)) below the
  /// paper's lowest drive, so the bottom wall is dynamically clamped.
  ServoSettings servo{6.0, 3e-4, 0.0};
};

/// One frequency step's samples; every vector has one entry per sample.
struct AcStepRecord {
  Real omega = 0, amplitude = 0, drive_strain = 0;  ///< eps_drive = A / <l_y>
  Real start_time = 0, mean_height = 0;             ///< [s], <l_y> [m]
  int periods = 0, averaging_periods = 0, samples_per_period = 0;
  std::int64_t layer_beads = 0;
  std::vector<Real> time;             ///< [s]
  std::vector<Real> layer_height;     ///< l(t) = mean y(top section) - mean y(bottom section) [m]
  std::vector<Real> coordination;     ///< Z_c(t) of the layer's beads
  std::vector<Real> slipping_ratio;   ///< SCR(t) of contacts touching the layer
  std::vector<Real> layer_kinetic;    ///< translational kinetic energy of the layer [J]
  std::vector<Real> total_kinetic;    ///< of the whole sample [J]
  std::vector<Real> bottom_y, top_y;  ///< wall positions [m]
  std::vector<Real> bottom_stress, top_stress;  ///< wall normal stresses [Pa]
  std::vector<std::vector<Real>> slab_y;        ///< [slab][sample] mean y of each slab's beads
  Real layer_mass = 0;                          ///< [kg]
  Real sample_mass = 0;                         ///< M_g [kg]
  double wall_seconds = 0;
  nlohmann::json to_json() const;  ///< all series included
};

/// Drives the top wall with A sin(omega (t - t0)) for N periods while the bottom servo holds
/// sigma; the state at the end is the start of the next frequency (continuous sweep).
AcStepRecord run_ac_step(dem::DemState& state, const AcStepParams& params, StageContext& context);

/// A sweep: one AC step per frequency, in order; `on_step` (if set) sees each finished step
/// (the workflow engine checkpoints there).
std::vector<AcStepRecord> run_sweep(
    dem::DemState& state, const AcStepParams& base, const std::vector<Real>& omegas,
    StageContext& context,
    const std::function<void(std::size_t, const AcStepRecord&)>& on_step = {});

/// The paper's plan: 6.2e3 to 6.2e5 rad/s by 1.9e2 rad/s (3,226 frequencies).
std::vector<Real> linear_frequency_plan(Real first, Real last, Real step);

/// Material override at a stage boundary (the paper's friction study): takes effect at the next
/// step without re-preparing the sample.
void override_friction(dem::DemState& state, Real friction);

}  // namespace gs::protocols
