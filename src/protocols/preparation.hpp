#pragma once
// Stages 2-4 of sample preparation (paper, "Granular sample preparation"): compaction by servo
// walls, perturbation by a sinusoidal bottom wall, relaxation; and the prepared sample's record.
//
// Each stage runs for its paper duration unless its convergence criterion (EquilibriumCriterion)
// holds first; the report says which ended it and when.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "dem/state/dem_state.hpp"
#include "protocols/stage_context.hpp"

namespace gs::protocols {

/// Measured equilibrium test, evaluated every `check_interval` of simulated time. It holds when,
/// at `consecutive` checks in a row: every servo wall's stress is within stress_tolerance of its
/// target; the translational kinetic energy is below kinetic_ratio times the elastic energy
/// stored in the contacts (rotational energy is excluded on purpose: CDT rolling resistance keeps
/// a spin chatter in a static packing); and the sample height changed by less than
/// height_tolerance (relative) over the last `window` of simulated time.
struct EquilibriumCriterion {
  bool enabled = true;
  Real stress_tolerance = 0.01;
  Real kinetic_ratio = 1e-4;
  Real height_tolerance = 2e-5;
  Real window = 2e-3;          ///< [s]
  Real check_interval = 2e-4;  ///< [s]
  int consecutive = 3;
  Real min_duration = 0;  ///< never end before this stage time [s]
};

struct ServoSettings {
  Real max_speed = 6.0;  ///< v_max [m/s] (paper)
  Real gain_p = 0.02;    ///< relative-error gain, see dem::ServoLaw
  Real gain_i = 0.0;
};

struct CompactionParams {
  Real stress = 1e5;    ///< target confining stress sigma [Pa]
  Real duration = 0.2;  ///< Delta t_1 [s] (paper)
  ServoSettings servo;  ///< both walls; the bottom wall's v_max falls linearly to 0
  EquilibriumCriterion criterion;
};

struct PerturbationParams {
  Real stress = 1e5;               ///< top wall servo target [Pa]
  Real duration = 2.0;             ///< Delta t_2 [s] (paper)
  Real omega = 1.26e5;             ///< [rad/s] (paper)
  Real relative_amplitude = 5e-5;  ///< A = relative_amplitude * l_y at the stage start
  ServoSettings servo;
  /// Off by default: the stage's purpose is to shake the packing for its whole duration.
  EquilibriumCriterion criterion{.enabled = false};
};

struct RelaxationParams {
  Real stress = 1e5;
  Real duration = 7.8;  ///< Delta t_3 [s] (paper)
  ServoSettings servo;
  EquilibriumCriterion criterion;
};

struct StageReport {
  std::string stage;
  StageEnd end = StageEnd::completed;
  std::string reason;       ///< the criterion's numbers when it ended the stage
  Real simulated_time = 0;  ///< stage duration actually run [s]
  std::int64_t steps = 0;
  double wall_seconds = 0;
  nlohmann::json to_json() const;
};

/// Resumable position inside a preparation stage (serialised into checkpoints as JSON).
struct StageCursor {
  Real start_time = 0;
  std::int64_t steps_done = 0;
  Real start_height = 0;  ///< l_y at the stage start (sets the perturbation amplitude)
  Real next_check = 0;    ///< stage time of the next criterion check [s]
  int passed_checks = 0;
  std::vector<Real> check_times, check_heights;  ///< recent (t, l_y) for the height window
  nlohmann::json to_json() const;
  static StageCursor from_json(const nlohmann::json& j);
};

StageReport run_compaction(dem::DemState& state, const CompactionParams& params,
                           StageContext& context, std::optional<StageCursor> resume = {});
StageReport run_perturbation(dem::DemState& state, const PerturbationParams& params,
                             StageContext& context, std::optional<StageCursor> resume = {});
StageReport run_relaxation(dem::DemState& state, const RelaxationParams& params,
                           StageContext& context, std::optional<StageCursor> resume = {});

/// The prepared sample's record (paper: l_y, phi, Z, bead counts, mass, stresses).
struct SampleRecord {
  Real height = 0;                         ///< l_y [m]
  Real packing_fraction = 0;               ///< solid volume / volume between the walls
  Real coordination = 0;                   ///< bead-bead contacts per bead, all beads
  Real coordination_without_rattlers = 0;  ///< over beads with >= 2 contacts (walls counted)
  std::int64_t rattlers = 0;
  std::int64_t small_beads = 0, large_beads = 0;
  Real mass = 0;                                                               ///< M_g [kg]
  Real stress_bottom = 0, stress_top = 0;                                      ///< [Pa]
  Real kinetic_translational = 0, kinetic_rotational = 0, elastic_energy = 0;  ///< [J]
  nlohmann::json to_json() const;
};

SampleRecord record_sample(const dem::DemState& state);

}  // namespace gs::protocols
