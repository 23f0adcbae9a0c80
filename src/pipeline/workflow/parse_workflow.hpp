#pragma once
// Strict validation of a workflow file (docs/workflow-format.md). Nothing runs and nothing is
// written before this has accepted the whole document: every error names the JSON path, the
// value found and what was expected; unknown keys are errors; physically impossible values
// (a negative radius, N' > N, sigma <= 0 ...) are refused with the reason.

#include <string>

#include "io/json_reader.hpp"
#include "pipeline/workflow/workflow.hpp"

namespace gs::pipeline {

/// Parses and validates; throws gs::InputError on the first problem. `fallback_name` names the
/// campaign when the document has no "name" (e.g. the file's stem).
Workflow parse_workflow(const io::Json& document, const std::string& fallback_name = "workflow");

/// Reads `file` (a JSON syntax error names the file, line and column) and parses it.
Workflow load_workflow(const std::string& file);

/// A warning when integration.dt is above the safe time step of the samples' smallest beads
/// (dem/integrate/time_step_rule.hpp; far above it parse_workflow refuses); empty otherwise.
std::string time_step_warning(const Workflow& workflow);

/// The document of a workflow file, for commands that need both (run reports the file).
io::Json read_workflow_json(const std::string& file);

/// sigma_k = from (to/from)^(k/(count-1)), k = 0..count-1 (exact at both ends).
std::vector<Real> log_spaced(Real from, Real to, int count);

}  // namespace gs::pipeline
