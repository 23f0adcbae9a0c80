#pragma once
// The stages that advance a DEM state: packing, preparation, the quasi-static cycles and the
// sweep. Each wraps the protocols layer with the engine's checkpoint and resume logic.

#include "pipeline/stages/stage.hpp"

namespace gs::pipeline {

StageResult run_packing_stage(const NodeSpec& node, StageEnv& env, const std::string& staging);
/// A prepared sample from the checkpoint file at node.runtime["path"], refused when its bytes are
/// no longer the ones the key was made from; its entry is that of a preparation.
StageResult run_sample_file_stage(const NodeSpec& node, const std::string& staging);
StageResult run_preparation_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                                  const std::string& staging);
StageResult run_cycle_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                            const std::string& staging);
StageResult run_sweep_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                            const std::string& staging);

}  // namespace gs::pipeline
