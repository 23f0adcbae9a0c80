#pragma once
// The loop shared by the preparation stages: run a planned duration in chunks, test the
// equilibrium criterion at fixed step intervals, report progress, checkpoint, honour stops.

#include <functional>
#include <optional>
#include <string>

#include "protocols/preparation.hpp"

namespace gs::protocols {

struct StageLoop {
  std::string name;
  Real duration = 0;  ///< planned stage time [s]
  EquilibriumCriterion criterion;
  /// Sets the wall laws when the stage starts (not on resume: the laws are in the state).
  std::function<void(dem::DemState&, const StageCursor&)> configure;
  /// Called before each chunk with the stage time, e.g. to ramp a servo's v_max.
  std::function<void(dem::DemState&, Real stage_time)> before_chunk;
};

StageReport run_stage_loop(dem::DemState& state, const StageLoop& loop, StageContext& context,
                           std::optional<StageCursor> resume);

/// Evaluates the criterion's instantaneous parts (servo stresses, kinetic/elastic ratio) and
/// the height window stored in the cursor; returns the numbers as text in `detail`.
bool equilibrium_holds(const dem::DemState& state, const EquilibriumCriterion& c,
                       StageCursor& cursor, Real stage_time, std::string& detail);

}  // namespace gs::protocols
