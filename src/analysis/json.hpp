#pragma once
// JSON form of every analysis result (nlohmann::json, found by ADL: `nlohmann::json j = fit;`),
// so that the workflow engine can cache results. Non-finite numbers and empty optionals are
// written as null; enums as lower-case strings.

#include <nlohmann/json.hpp>

#include "analysis/fields.hpp"
#include "analysis/hertz_scaling.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/power_law.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/softening.hpp"
#include "analysis/sound_speed.hpp"
#include "analysis/spectrum.hpp"

namespace gs::analysis {

/// A scalar result (analysis/fields.hpp) as one object of its fields.
template <ScalarResult T>
void to_json(nlohmann::json& j, const T& result);

void to_json(nlohmann::json& j, const ModeShape& m);
void to_json(nlohmann::json& j, const Spectrum& s);
void to_json(nlohmann::json& j, const PeakSearch& s);
void to_json(nlohmann::json& j, ModeFate f);
void to_json(nlohmann::json& j, const TrackedMode& m);
void to_json(nlohmann::json& j, const ModeTracking& t);
void to_json(nlohmann::json& j, const SofteningOnset& s);
void to_json(nlohmann::json& j, const ResonanceCurve& c);
void to_json(nlohmann::json& j, const HertzCollapse& h);
void to_json(nlohmann::json& j, CompressionRelation r);
void to_json(nlohmann::json& j, ShearRelation r);
void to_json(nlohmann::json& j, DensityKind k);

}  // namespace gs::analysis
