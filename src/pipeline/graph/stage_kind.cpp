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

// A stage's version changes whenever its results change for the same parameters, so that results
// cached or checkpointed by older code are recomputed rather than continued. The DEM stages that
// step (preparation, compression, shear at 4, sweep at 6): the set-up evaluation uses the history
// as given (no v_t dt increment) and leaves a servo wall's velocity to its first step; the
// bead-wall rolling torque uses the lever R (ARCHITECTURE.md, "Scenes in and out"); and a wall
// contact evaluates the one contact law of the bead pairs (dem/contact/contact_law.hpp), whose
// products and sums are fused into FMAs differently from the Eigen form it replaced, so a wall's
// force differs in its last bits and every trajectory from its first wall contact. The sweep
// besides: the bottom wall holds the drive-period mean stress (PeriodServoLaw) and every step
// records its confinement. Peaks at version 4: every peak carries the 1σ of its height, and (as
// the moduli at 4, the spectrum at 3 and the mode tracking at 2) its table stores the units of
// its dimensional columns, which the export reads into the CSV headers. Sample
// file at version 2: a scene's beads are sorted by cell as they enter (a checkpoint's are not),
// so that a sweep of a scene runs at the speed of a prepared sample; the bead order changes the
// order of the force sums, and so the bits.
constexpr KindInfo kKinds[] = {
    {StageKind::packing, "packing", 3, true},
    {StageKind::preparation, "preparation", 4, true},
    {StageKind::compression, "compression", 4, true},
    {StageKind::shear, "shear", 4, true},
    {StageKind::moduli, "moduli", 4, false},
    {StageKind::moduli_vs_stress, "moduli_vs_stress", 3, false},
    {StageKind::sweep, "sweep", 6, true},
    {StageKind::spectrum, "spectrum", 3, false},
    {StageKind::peaks, "peaks", 4, false},
    {StageKind::mode_tracking, "mode_tracking", 2, false},
    {StageKind::hertz_collapse, "hertz_collapse", 1, false},
    {StageKind::layer_stats, "layer_stats", 2, false},
    {StageKind::mode_shapes, "mode_shapes", 1, false},
    {StageKind::resonance_modulus, "resonance_modulus", 1, false},
    {StageKind::sample_file, "sample_file", 2, false},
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
