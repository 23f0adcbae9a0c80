#pragma once
// The paper's check of the static modulus against the resonance: c = lambda omega / 2 pi with
// lambda = 2 l_y, and rho c^2, beside the compression cycle's P-wave modulus at the same stress.

#include <vector>

#include "pipeline/graph/campaign.hpp"
#include "pipeline/store/artifact.hpp"

namespace gs::pipeline {

/// inputs: the tracked modes at one stress, the prepared sample, and (when the cycles ran) the
/// moduli at that stress.
Artifact resonance_modulus(const NodeSpec& node, const std::vector<Artifact>& inputs);

}  // namespace gs::pipeline
