#pragma once
// Where a campaign comes from: a workflow file, or the embedded copy of workflows/demo.json.

#include <string>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/workflow/workflow.hpp"

namespace gs::pipeline {

struct LoadedWorkflow {
  std::string source;  ///< the file, or "(embedded workflows/demo.json)"
  Workflow workflow;
  Campaign campaign;
};

/// Validates and expands; an empty `file` loads the embedded demo. Throws gs::InputError, with
/// the file name, on any problem; nothing is written.
LoadedWorkflow load_campaign(const std::string& file);

/// The same from a workflow's JSON text (an embedded workflow); `source` names it in messages.
LoadedWorkflow load_campaign_text(const char* json, const std::string& source,
                                  const std::string& name);

/// The embedded workflows/accuracy-quick.json (`grainsweep bench accuracy --quick`).
const char* embedded_accuracy_quick_json();

/// The embedded demo workflow's JSON text.
const char* embedded_demo_json();

}  // namespace gs::pipeline
