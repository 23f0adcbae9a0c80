#pragma once
// The analysis stages: pure functions of their input artifacts (no DEM state), so that changing
// an analysis parameter reruns only these. An analysis that cannot give a number for the data
// at hand (too few peaks for a collapse, a cycle with nu outside (-1, 0.5)) still succeeds: its
// artifact says "available": false and why, and that answer is cached like any other.

#include "pipeline/stages/stage.hpp"

namespace gs::pipeline {

StageResult run_analysis_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                               const std::string& staging);

}  // namespace gs::pipeline
