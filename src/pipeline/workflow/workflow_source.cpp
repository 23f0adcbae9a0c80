#include "pipeline/workflow/workflow_source.hpp"

#include "core/error.hpp"
#include "pipeline/embedded_workflows.hpp"
#include "pipeline/workflow/parse_workflow.hpp"

namespace gs::pipeline {

namespace {

void expand_into(LoadedWorkflow& w) {
  try {
    w.campaign = expand(w.workflow);
  } catch (const InputError& e) {
    throw InputError(msg(w.source, ": ", e.what()));
  }
}

}  // namespace

const char* embedded_demo_json() {
  return kDemoWorkflowJson;
}

const char* embedded_accuracy_quick_json() {
  return kAccuracyQuickWorkflowJson;
}

LoadedWorkflow load_campaign_text(const char* json, const std::string& source,
                                  const std::string& name) {
  LoadedWorkflow w;
  w.source = source;
  try {
    w.workflow = parse_workflow(io::Json::parse(json), name);
  } catch (const InputError& e) {
    throw InputError(msg(source, ": ", e.what()));
  }
  expand_into(w);
  return w;
}

LoadedWorkflow load_campaign(const std::string& file) {
  if (file.empty())
    return load_campaign_text(kDemoWorkflowJson, "(embedded workflows/demo.json)", "demo");
  LoadedWorkflow w;
  w.source = file;
  w.workflow = load_workflow(file);
  expand_into(w);
  return w;
}

}  // namespace gs::pipeline
