#pragma once
// AC-step records in the cache: each finished frequency step as a small artifact (one file per
// step while the sweep runs, in its partial directory) and the finished sweep as one artifact
// with a "steps" table (one row of scalars per frequency) and a "series" table (the sampled
// series of every step, one after the other, with the step index in column "step").

#include <vector>

#include "pipeline/store/artifact.hpp"
#include "pipeline/workflow/workflow.hpp"
#include "protocols/ac_drive.hpp"

namespace gs::pipeline {

/// Keeps the series the cache stores (see SeriesStorage): with `window`, the last
/// min(N, N' + 1) periods.
void trim_record(protocols::AcStepRecord& record, SeriesStorage storage);

Artifact step_artifact(const protocols::AcStepRecord& record);
protocols::AcStepRecord step_from_artifact(const Artifact& a);

/// The finished sweep's artifact (summary `meta` merged in).
Artifact sweep_artifact(const std::vector<protocols::AcStepRecord>& records,
                        const nlohmann::json& meta);

/// One step's record back from a sweep artifact.
protocols::AcStepRecord sweep_step(const Artifact& sweep, std::size_t step);
std::size_t sweep_step_count(const Artifact& sweep);

}  // namespace gs::pipeline
