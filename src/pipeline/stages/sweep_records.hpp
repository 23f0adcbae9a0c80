#pragma once
// AC-step records in the cache: each finished frequency step as a small artifact (one file per
// step while the sweep runs, in its partial directory) and the finished sweep as one artifact
// with a "steps" table (one row of scalars per frequency) and a "series" table (the sampled
// series of every step, one after the other, with the step index in column "step").

#include <vector>

#include "pipeline/store/artifact.hpp"
#include "pipeline/workflow/workflow.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/frequency_plan.hpp"

namespace gs::pipeline {

/// Keeps the series the cache stores (see SeriesStorage): with `window`, the last
/// min(N, N' + 1) periods.
void trim_record(protocols::AcStepRecord& record, SeriesStorage storage);

Artifact step_artifact(const protocols::AcStepRecord& record);
protocols::AcStepRecord step_from_artifact(const Artifact& a);

/// The finished sweep's artifact (summary `meta` merged in).
Artifact sweep_artifact(const std::vector<protocols::AcStepRecord>& records,
                        const nlohmann::json& meta);

/// The probe layer's ε_local amplitude of one step (the spectrum's default fit: fundamental only,
/// trimmed edges), which is what a refined frequency plan looks for peaks in.
double step_local_strain(const protocols::AcStepRecord& record);

/// What a sweep cost: steps executed (superseded refinements included), the DEM steps, the
/// simulated time at time step `dt` [s], the periods driven and the wall time, per plan level.
nlohmann::json sweep_cost(const std::vector<protocols::AcStepRecord>& executed_records,
                          const std::vector<protocols::ExecutedStep>& executed, double dt,
                          std::size_t spectrum_steps);

/// A column of the stored AC step record: its name and unit ("" when dimensionless).
struct RecordColumn {
  const char* name;
  const char* unit;
};
/// The scalars of a step (a step file's summary; one row of a sweep's "steps" table, which adds
/// first_row and rows) and its series (the "series" table, which adds slab_0 ... and step).
std::vector<RecordColumn> ac_step_scalar_columns();
std::vector<RecordColumn> ac_step_series_columns();

/// One step's record back from a sweep artifact.
protocols::AcStepRecord sweep_step(const Artifact& sweep, std::size_t step);
std::size_t sweep_step_count(const Artifact& sweep);

}  // namespace gs::pipeline
