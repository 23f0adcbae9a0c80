#include "pipeline/graph/stage_kind.hpp"

#include "core/error.hpp"

namespace gs::pipeline {

namespace {

struct KindInfo {
  StageKind kind;
  const char* name;
  int version;
  bool dem;
};

// DEM stages at version 2: the stepper of 2026-12-13 (session 4) changed the last bits of every
// trajectory (the pair kernel's FMA contractions, and Verlet rebuilds decided on the exact
// displacement), so results cached or checkpointed by the earlier stepper are recomputed rather
// than continued.
// Version 3: the set-up evaluation uses the history as given (no v_t dt increment) and leaves a
// servo wall's velocity to its first step, and the bead-wall rolling torque uses the lever R
// (ARCHITECTURE.md, "Scenes in and out"): every trajectory differs from its first step.
constexpr KindInfo kKinds[] = {
    {StageKind::packing, "packing", 3, true},
    {StageKind::preparation, "preparation", 3, true},
    {StageKind::compression, "compression", 3, true},
    {StageKind::shear, "shear", 3, true},
    {StageKind::moduli, "moduli", 1, false},
    {StageKind::moduli_vs_stress, "moduli_vs_stress", 1, false},
    {StageKind::sweep, "sweep", 3, true},
    {StageKind::spectrum, "spectrum", 1, false},
    {StageKind::peaks, "peaks", 1, false},
    {StageKind::mode_tracking, "mode_tracking", 1, false},
    {StageKind::hertz_collapse, "hertz_collapse", 1, false},
    {StageKind::layer_stats, "layer_stats", 1, false},
};

const KindInfo& info(StageKind kind) {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return k;
  GS_ASSERT(false, "unknown stage kind");
}

}  // namespace

int stage_version(StageKind kind) {
  return info(kind).version;
}
const char* to_string(StageKind kind) {
  return info(kind).name;
}
bool is_dem_stage(StageKind kind) {
  return info(kind).dem;
}

StageKind stage_kind_from_string(const std::string& name) {
  for (const KindInfo& k : kKinds)
    if (name == k.name) return k.kind;
  throw InputError(msg("unknown stage kind \"", name, "\""));
}

}  // namespace gs::pipeline
