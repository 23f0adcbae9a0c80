#pragma once
// The kinds of node a campaign expands into, and the version numbers that enter cache keys.

#include <cstdint>
#include <string>

namespace gs::pipeline {

enum class StageKind {
  packing,            ///< random insertion of the beads (one per seed)
  preparation,        ///< compaction, perturbation, relaxation at one sigma
  compression,        ///< quasi-static compression cycle
  shear,              ///< quasi-static shear cycle
  moduli,             ///< K, G from the two cycles
  moduli_vs_stress,   ///< K(sigma), G(sigma) and their power laws
  sweep,              ///< AC drive, one frequency step after the other
  spectrum,           ///< local strain, Z_c, SCR per frequency
  peaks,              ///< resonance peaks of one spectrum
  mode_tracking,      ///< modes followed through the amplitudes, softening onsets
  hertz_collapse,     ///< Hertz scaling collapse over the stresses
  layer_stats,        ///< Z_c, SCR, v_local/v_drive at resonance
  mode_shapes,        ///< strain and displacement profiles at each resonance of a sweep
  resonance_modulus,  ///< rho c^2 from the first resonance against the cycles' modulus
  sample_file,        ///< a prepared sample read from a checkpoint file (no packing)
};

/// Bumped whenever the meaning of the key's bytes changes (canonical form, fields hashed).
inline constexpr int kKeySchemaVersion = 1;

/// Per-stage code version: bump when a stage's code changes its results, so that exactly that
/// stage and everything downstream (whose keys include its key) is recomputed.
int stage_version(StageKind kind);

const char* to_string(StageKind kind);
StageKind stage_kind_from_string(const std::string& name);

/// Stages that advance a DEM state (they hold a state while running, and take a limiter token).
bool is_dem_stage(StageKind kind);

}  // namespace gs::pipeline
