#pragma once
// Protocol and analysis parameters as JSON and back. A node's parameters are hashed into its key
// in this form, and the stage that runs the node parses them back from the same JSON, so what
// runs is exactly what was hashed.

#include <nlohmann/json.hpp>

#include <vector>

#include "pipeline/workflow/workflow.hpp"
#include "protocols/frequency_plan.hpp"

namespace gs::pipeline::params {

using Json = nlohmann::json;

Json packing_to_json(const protocols::PackingParams& p);
protocols::PackingParams packing_from_json(const Json& j);

/// The three preparation stages at one stress.
struct Preparation {
  protocols::CompactionParams compaction;
  protocols::PerturbationParams perturbation;
  protocols::RelaxationParams relaxation;
};
Json preparation_to_json(const Preparation& p);
Preparation preparation_from_json(const Json& j);

Json cycle_to_json(const protocols::CycleParams& p);
protocols::CycleParams cycle_from_json(const Json& j);

/// One sweep node: the step template (stress and amplitude set), the plan and the friction.
struct Sweep {
  protocols::AcStepParams step;
  std::vector<Real> omegas;
  Real friction = 0.22;
  SeriesStorage series = SeriesStorage::window;
  Real dt = 0;  ///< time step of the sweep [s]; 0: the prepared sample's
  /// Off: `omegas` is the whole plan. On: `omegas` is the coarse grid it refines.
  protocols::RefinementSettings refinement;
};
/// A fixed plan's parameters carry no refinement entry, so its cache key is the one it had
/// before plans could be refined.
Json sweep_to_json(const Sweep& s);
Sweep sweep_from_json(const Json& j);

Json refinement_to_json(const protocols::RefinementSettings& r);
protocols::RefinementSettings refinement_from_json(const Json& j);

Json peaks_to_json(const analysis::PeakOptions& p);
analysis::PeakOptions peaks_from_json(const Json& j);

Json hertz_to_json(const analysis::HertzScalingOptions& h);
analysis::HertzScalingOptions hertz_from_json(const Json& j);

Json softening_to_json(const analysis::SofteningOptions& s);
analysis::SofteningOptions softening_from_json(const Json& j);

}  // namespace gs::pipeline::params
