#include "pipeline/workflow/workflow_source.hpp"

#include "core/error.hpp"
#include "pipeline/embedded_demo.hpp"
#include "pipeline/workflow/parse_workflow.hpp"

namespace gs::pipeline {

const char* embedded_demo_json() {
  return kDemoWorkflowJson;
}

LoadedWorkflow load_campaign(const std::string& file) {
  LoadedWorkflow w;
  if (file.empty()) {
    w.source = "(embedded workflows/demo.json)";
    try {
      w.workflow = parse_workflow(io::Json::parse(kDemoWorkflowJson), "demo");
    } catch (const InputError& e) {
      throw InputError(msg("embedded workflows/demo.json: ", e.what()));
    }
  } else {
    w.source = file;
    w.workflow = load_workflow(file);
  }
  try {
    w.campaign = expand(w.workflow);
  } catch (const InputError& e) {
    throw InputError(msg(w.source, ": ", e.what()));
  }
  return w;
}

}  // namespace gs::pipeline
