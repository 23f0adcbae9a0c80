#pragma once
// Stage 7: the AC-drive frequency step and sweep (paper, "Tests under compressional vibration",
// "Slipping contact ratio and coordination number").

#include <nlohmann/json.hpp>

#include <functional>
#include <vector>

#include "dem/state/dem_state.hpp"
#include "dem/stepper.hpp"
#include "protocols/preparation.hpp"

namespace gs::protocols {

struct ProbeLayout {
  Real layer_bottom = 0.2;        ///< probe layer from 0.2 l_y ...
  Real layer_top = 0.4;           ///< ... to 0.4 l_y (paper)
  Real section_thickness = 7e-4;  ///< thickness of the tagged sections at both layer ends [m]
  int slabs = 10;                 ///< horizontal slabs across the sample (mode shapes)
};

/// What the bottom wall is, dynamically, while the top wall drives. The paper holds the
/// confining stress with a servo on the bottom wall; how that wall responds at the drive
/// frequency decides the acoustic boundary condition, so it is a stated choice.
enum class BottomBoundary {
  /// dem::PeriodServoLaw: holds the drive-period mean stress, clamped at the drive frequency.
  period_servo,
  /// dem::ServoLaw on the instantaneous stress (the reference code's law): a dashpot of
  /// impedance sigma / (k_p v_max) at every frequency.
  reference_servo,
  /// Fixed during each step's drive; between steps the drive pauses for `settle_periods` while
  /// the period servo restores the confining stress.
  fixed,
};
const char* to_string(BottomBoundary b);
BottomBoundary bottom_boundary_from_string(const std::string& name);  ///< throws InputError

struct PeriodServoSettings {
  Real gain_p = 1.0;     ///< per drive period, see dem::PeriodServoLaw
  Real gain_i = 0.2;     ///< per drive period squared
  Real max_speed = 6.0;  ///< [m/s]
};

struct BoundarySettings {
  BottomBoundary kind = BottomBoundary::period_servo;
  PeriodServoSettings period_servo;
  /// reference_servo's law. k_p = 3e-4 puts its corner frequency (M k_p v_max / (l_y sigma))
  /// below the paper's lowest drive; the reference preparation's k_p = 0.02 would make it a
  /// dashpot close to the packing's rho c at 100 kPa.
  ServoSettings reference{6.0, 3e-4, 0.0};
  int settle_periods = 20;  ///< fixed: drive periods of re-equilibration before each step
  /// A step that ends unconfined (a rearrangement the servo had not yet followed when the
  /// averaging window began) is driven again, from the state it ended in, up to this many
  /// times; its record is the last drive's. Steps that stay unconfined are still flagged.
  int repeat_unconfined = 2;
};

/// Ends a step before its N periods once the probe layer's oscillation has settled
/// (analysis::settling on its height l(t)): checked at the end of every period from
/// max(min_periods, N', 2 window_periods) on.
struct SteadyStateEnd {
  bool enabled = false;
  int window_periods = 10;  ///< each of the two compared windows [periods]
  int min_periods = 0;      ///< never end before this many periods
  Real tolerance = 0.01;    ///< relative change of the complex strain amplitude
};

struct AcStepParams {
  Real stress = 1e5;            ///< confining stress the bottom wall holds [Pa]
  Real omega = 1e5;             ///< drive angular frequency [rad/s]
  Real amplitude = 1e-7;        ///< A_drive [m]
  int periods = 100;            ///< N (paper)
  int averaging_periods = 60;   ///< N' (paper); the analysis uses the last N' periods
  int samples_per_period = 50;  ///< (paper)
  ProbeLayout probe;
  BoundarySettings boundary;
  /// A step whose bottom-wall stress, averaged over its last N' periods, is further than this
  /// fraction from sigma has lost its confinement and is flagged (AcStepRecord::confined).
  Real confinement_tolerance = 0.02;
  SteadyStateEnd steady_state;
};

/// One frequency step's samples; every vector has one entry per sample.
struct AcStepRecord {
  Real stress = 0;                                  ///< target confining stress sigma [Pa]
  Real omega = 0, amplitude = 0, drive_strain = 0;  ///< eps_drive = A / <l_y>
  Real start_time = 0, mean_height = 0;             ///< [s], <l_y> [m]
  /// periods: driven (N, or fewer when the steady-state end stopped the step early).
  int periods = 0, averaging_periods = 0, samples_per_period = 0;
  bool settled = false;  ///< ended by the steady-state test
  std::int64_t layer_beads = 0;
  /// Confinement over the last N' periods: the mean stress on each wall, and the least and
  /// greatest of its drive-period means [Pa]; the bottom wall's travel into the sample over the
  /// whole step [m]; whether the bottom mean stayed within the tolerance of sigma.
  Real bottom_mean_stress = 0, bottom_period_min = 0, bottom_period_max = 0;
  Real top_mean_stress = 0, top_period_min = 0, top_period_max = 0;
  Real bottom_travel = 0;
  bool confined = true;
  int drives = 0;                     ///< times the step was driven (> 1: repeated unconfined)
  std::int64_t dem_steps = 0;         ///< steps taken, re-equilibration and repeats included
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
};

/// Drives the top wall with A sin(omega (t - t0)) for N periods while the bottom wall holds sigma
/// as `params.boundary` says; the state at the end is the start of the next frequency
/// (continuous sweep). The stepper's state is advanced; a sweep passes the same stepper to every
/// step. Returns early (an incomplete record) when the context's stop is raised.
AcStepRecord run_ac_step(dem::Stepper& stepper, const AcStepParams& params, StageContext& context);
/// The same with a stepper of its own.
AcStepRecord run_ac_step(dem::DemState& state, const AcStepParams& params, StageContext& context);

/// A sweep: one AC step per frequency, in order, on one stepper; `on_step` (if set) sees each
/// finished step (the workflow engine checkpoints there).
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
