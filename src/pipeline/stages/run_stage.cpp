#include "pipeline/stages/analysis_stages.hpp"
#include "pipeline/stages/dem_stages.hpp"
#include "pipeline/stages/stage.hpp"

namespace gs::pipeline {

StageResult run_stage(const Campaign& c, std::size_t index, StageEnv& env,
                      const std::string& staging) {
  const NodeSpec& node = c.nodes.at(index);
  switch (node.kind) {
    case StageKind::packing:
      return run_packing_stage(node, env, staging);
    case StageKind::sample_file:
      return run_sample_file_stage(node, staging);
    case StageKind::preparation:
      return run_preparation_stage(c, node, env, staging);
    case StageKind::compression:
    case StageKind::shear:
      return run_cycle_stage(c, node, env, staging);
    case StageKind::sweep:
      return run_sweep_stage(c, node, env, staging);
    default:
      return run_analysis_stage(c, node, env, staging);
  }
}

}  // namespace gs::pipeline
