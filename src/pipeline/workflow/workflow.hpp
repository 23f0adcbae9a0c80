#pragma once
// A campaign as the engine sees it after validation (docs/workflow-format.md): every field holds
// its final value, the paper's unless the workflow file said otherwise.

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/hertz_scaling.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/softening.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/frequency_plan.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

namespace gs::pipeline {

struct SampleSpec {
  std::vector<std::uint64_t> seeds{1};
  /// Bead counts, radii, box, material and integration settings; `seed` is set per node.
  protocols::PackingParams packing;
  std::vector<Real> stresses;  ///< confining stresses sigma [Pa], increasing
  /// A prepared sample read from a checkpoint file in place of packing and preparation (empty:
  /// none). `packing` then describes that sample (its beads, box, material and settings), and
  /// the file's SHA-256 keys the node, so the same bytes under another name are the same sample.
  std::string checkpoint;
  std::string checkpoint_sha256;
};

struct PreparationSpec {
  protocols::CompactionParams compaction;
  protocols::PerturbationParams perturbation;
  protocols::RelaxationParams relaxation;
  // Checkpoint cadence (not part of any cache key: it does not change results).
  Real checkpoint_simulated_time = 0.01;  ///< [s] of simulated time between checkpoints
  Real checkpoint_wall_time = 300;        ///< [s] of wall time between checkpoints
};

struct CycleSpec {
  bool enabled = true;
  protocols::CycleParams params;
};

/// How a sweep keeps its time series in the cache.
enum class SeriesStorage {
  window,  ///< the last N' + 1 periods of each step: what the analysis reads, plus one period
           ///< that supports the moving-average detrend at the window's left edge
  full,    ///< all N periods
};

struct SweepSpec {
  std::string name;
  std::vector<Real> stresses;  ///< subset of the sample stresses [Pa]
  /// Subset of the sample seeds the group sweeps (all by default): a campaign can measure K and G
  /// on many packings and drive only some of them.
  std::vector<std::uint64_t> seeds;
  std::vector<Real> amplitudes;  ///< A_drive [m], increasing
  std::vector<Real> omegas;      ///< frequency plan [rad/s], increasing
  std::vector<Real> friction;    ///< mu_s variants; each gives its own sweeps
  protocols::AcStepParams
      step;  ///< N, N', samples per period, probe, servo (stress/omega/A per node)
  SeriesStorage series = SeriesStorage::window;
  Real dt = 0;               ///< the sweep's time step [s]; 0: the sample's (integration.dt)
  int checkpoint_every = 1;  ///< frequency steps between checkpoints
  /// Off: `omegas` is the plan. On: `omegas` is a coarse grid refined around each resonance.
  protocols::RefinementSettings refinement;
};

enum class StrainAxisChoice { local_strain, drive_strain };

struct AnalysisSpec {
  int harmonics = 1;
  analysis::EdgeMode edge = analysis::EdgeMode::Trim;
  analysis::PeakOptions peaks;  ///< omega_max defaults to the paper's 2.5e5 rad/s
  /// Whether the peak search (and so mode tracking, softening onsets, the collapse and the layer
  /// statistics) also uses steps flagged for lost confinement.
  bool include_unconfined = false;
  analysis::TrackingOptions tracking;
  analysis::SofteningOptions softening;
  StrainAxisChoice softening_axis = StrainAxisChoice::local_strain;
  analysis::HertzScalingOptions hertz;
  StrainAxisChoice hertz_axis = StrainAxisChoice::local_strain;
  int hertz_mode = 0;  ///< tracked mode id whose resonance layer_stats reports (0: the first)
  /// Eq. (6) read for uniaxial strain, since x and z are periodic (lateral strain zero); the
  /// protocol command uses the same reading. "paper_as_written" gives the printed form.
  analysis::CompressionRelation moduli_relation = analysis::CompressionRelation::UniaxialStrain;
  /// Eq. (7) read with Delta x / l_y the engineering shear strain (G = slope); "paper_as_written"
  /// gives the printed sigma_yx = 2 G eps_yx (G = slope / 2). Both are reported.
  analysis::ShearRelation shear_relation = analysis::ShearRelation::EngineeringStrain;
  Real power_law_confidence = 0.95;
};

struct OutputSpec {
  bool snapshot_sweep_end = false;  ///< export also writes the state after each sweep
};

struct Workflow {
  std::string name;
  std::string description;
  SampleSpec samples;
  PreparationSpec preparation;
  CycleSpec cycles;
  std::vector<SweepSpec> sweeps;
  AnalysisSpec analysis;
  OutputSpec outputs;
};

}  // namespace gs::pipeline
