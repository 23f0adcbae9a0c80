#pragma once
// The mode-shape node: the standing wave's profile across the sample at each detected resonance
// of a sweep (the paper's Fig. 5), from the slab series the sweep stored.

#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/artifact.hpp"

namespace gs::pipeline {

/// inputs: the sweep's artifact, then its peaks' artifact.
Artifact mode_shapes(const NodeSpec& node, const std::vector<Artifact>& inputs);

}  // namespace gs::pipeline
