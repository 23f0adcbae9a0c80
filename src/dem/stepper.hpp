#pragma once
// The shared DEM stepper: every protocol advances its DemState through this one class.

#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/block_schedule.hpp"
#include "dem/halo_choice.hpp"
#include "dem/halo_plan.hpp"
#include "dem/i_side_layout.hpp"
#include "dem/integrate/row.hpp"
#include "dem/j_side_layout.hpp"
#include "dem/layout_cache.hpp"
#include "dem/material.hpp"
#include "dem/observe/contact_record.hpp"
#include "dem/observe/run_observer.hpp"
#include "dem/run_team.hpp"
#include "dem/simd/pair_kernel.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// Wall-clock split of the stepper's work, accumulated over its lifetime [s].
struct StepperTimers {
  /// forces: the pass of pair kernel and bead updates (walls, kicks, the next step's drift).
  double integrate = 0, neighbor = 0, forces = 0;
  /// Summed over the threads: time in the pair kernel, and in the runs of the force pass that
  /// contain it (their ratio is the pair kernel's share of that pass) [s].
  double pair_kernel_thread = 0, force_runs_thread = 0;
  /// Summed over the threads: time in the halo's evaluations, and in exporting ghosts or waiting
  /// for another run's (halo_plan.hpp) [s].
  double halo_thread = 0, ghost_thread = 0;
  /// Force passes of several thread runs, and those of them with the halo.
  std::int64_t multi_run_passes = 0, halo_passes = 0;
  std::int64_t candidate_rebuilds = 0;
  /// Passes that measured the displacements since the candidates' build (when the steps summed
  /// since then reached a rebuild's threshold).
  std::int64_t displacement_measures = 0;
  /// Lay-outs of the result records and halo plans (after a thin-list build or a change of the
  /// runs), and their wall time [s]; lay-outs taken again from the stepper's cache of recent
  /// runs, and halo plans whose histories were taken again from the thin list.
  std::int64_t layouts = 0, halo_plans = 0, layout_reuses = 0, halo_refreshes = 0;
  /// The halo of the last pass with one: candidates evaluated twice, ghost records.
  std::size_t halo_entries = 0, halo_ghosts = 0;
  double layout = 0;
};

/// One force pass as Stepper::set_pass_trace records it, times from the pass's start (before
/// any lay-out of its records or plan of its halo) [s]: what a benchmark needs to see where
/// several threads lose (a late start, the slower run, a pass slowed by the host).
struct ForcePassTime {
  double seconds = 0;     ///< the whole pass
  bool laid_out = false;  ///< its records were laid out anew (or its halo planned)
  bool halo = false;      ///< it used the halo (halo_plan.hpp)
  /// Per thread run: when it began and ended.
  std::vector<double> run_start, run_end;
};

class Stepper {
 public:
  /// threads: the threads of this stepper's passes (>= 1, the caller's included): its run team's
  /// and its TBB arena's. Results do not depend on it.
  Stepper(DemState& state, int threads = 1);

  /// Advances `steps` steps (fewer if *stop becomes true, checked at step boundaries); returns
  /// the steps taken. The contact model is chosen here, once, from the current material, so a
  /// material changed between calls takes effect at the next call. Throws NumericalError naming
  /// the step, the bead and the quantity when the state becomes invalid. An observer, if given,
  /// sees the live state after each step it asks for and may end the run there.
  std::int64_t run(std::int64_t steps, const std::atomic<bool>* stop = nullptr,
                   RunObserver* observer = nullptr);

  /// The thin contact list of the last force evaluation (for benchmarks and tests).
  const ContactCandidates& candidates() const { return candidates_; }

  /// Evaluates the forces of the state exactly as it is, without advancing time or contact
  /// history (what velocity Verlet needs before its first step): the springs act with the
  /// history as given (no v_t dt increment, as LIGGGHTS' set-up), the damping with the given
  /// bead and wall velocities. A servo wall keeps its velocity for the first step.
  void evaluate_forces();

  /// With recording on, each run's last force evaluation (and evaluate_forces) fills
  /// contact_record(): per-bead contact sums and wall contact forces for output. Off by default.
  void set_record_contacts(bool on) { record_contacts_ = on; }
  const ContactRecord& contact_record() const { return record_; }

  DemState& state() { return state_; }
  const DemState& state() const { return state_; }
  int threads() const { return threads_; }
  void set_timing(bool on) { timing_ = on; }
  /// The pair kernel's instruction set (simd_level.hpp; the default is default_pair_kernel_isa()).
  /// Results do not depend on it. Throws InputError if `isa` is not available here.
  void set_pair_kernel_isa(PairKernelIsa isa);
  PairKernelIsa pair_kernel_isa() const { return isa_; }
  const StepperTimers& timers() const { return timers_; }
  /// The threads of the per-step passes (their runs, and those taken over by another thread).
  const RunTeam& run_team() const { return team_; }
  /// Appends every force pass's times to *out while set (nullptr: off, the default).
  void set_pass_trace(std::vector<ForcePassTime>* out) { pass_trace_ = out; }
  /// Whether the result records of a force pass live in per-run rings (j_side_layout.hpp,
  /// i_side_layout.hpp; on by default). Results do not depend on it; off, for benchmarks, every
  /// record keeps its slot of the thin list.
  void set_result_rings(bool on) {
    result_rings_ = on;
    layout_current_ = false;
  }
  /// Whether the pair pass reads the contact constants through a table of the thin list's
  /// kinds of pair (CandidateLanes::coded, where it has few; on by default). Results do not
  /// depend on it; off, for benchmarks, it reads them per candidate.
  void set_pair_tables(bool on) { pair_tables_ = on; }
  bool pair_tables() const { return pair_tables_; }
  /// Whether a force pass of several thread runs exchanges ghost records and evaluates the
  /// candidates across runs twice (halo_plan.hpp): by default where measured faster
  /// (halo_choice.hpp). Results do not depend on it.
  void set_halo_mode(HaloMode mode) {
    halo_mode_ = mode;
    halo_choice_ = HaloChoice(mode == HaloMode::compared);
  }
  HaloMode halo_mode() const { return halo_mode_; }
  const HaloChoice& halo_choice() const { return halo_choice_; }
  /// The halo of the last multi-run force pass (for tests and benchmarks).
  const HaloPlan& halo_plan() const { return halo_; }
  /// The layouts of the last force pass (for tests and benchmarks).
  const JSideLayout& j_side_layout() const { return j_layout_; }
  const ISideLayout& i_side_layout() const { return i_layout_; }

 private:
  /// Loads: the state has external forces or force constraints (BeadLoads); without them the
  /// bead pass is compiled without that code.
  template <class Model, bool Loads>
  std::int64_t run_model(std::int64_t steps, const std::atomic<bool>* stop, RunObserver* observer);
  /// drift_next: also do the first half (kick and drift) of the next step, see run_model.
  /// history_dt: the time step of the tangential history increment (0: the history as given).
  template <class Model, bool Loads>
  void compute_forces(bool second_half_kick, bool drift_next, Real history_dt);
  void prepare();
  void rebuild_candidates();
  void refresh_pair_beads();  // pair_beads_ from the state
  /// Positions, velocities and spins back from pair_beads_, which hold them during a run.
  void store_bead_state();
  /// Copies the candidates' working history and status back to state_.pairs (see contacts.hpp).
  void store_pair_history();
  void raise_numerical_error() const;
  /// Bead k drifted further than `limit` [m] in this step.
  [[noreturn]] void raise_step_length_error(std::size_t k, Real limit) const;
  /// max |x - x at candidates_' build| over the beads, measured (a pass over the beads) [m].
  Real measured_displacement();
  /// Whether a bead is more than `distance` [m] from its position at the Verlet list's build.
  bool moved_beyond_list(Real distance) const;

  DemState& state_;
  int threads_;
  PairKernelIsa isa_;
  tbb::task_arena arena_;
  // The threads of the per-step passes (drift, force): started once, not through the arena,
  // whose other passes (list builds, deferred bead updates) are rare.
  RunTeam team_;
  // Which thread takes which blocks, one schedule per parallel pass (block_schedule.hpp), and one
  // for the force pass with the halo.
  BlockSchedule drift_schedule_, force_schedule_, halo_schedule_, measure_schedule_;
  /// Per bead block b: its candidates' lane groups start at block_groups_[b] (size blocks + 1).
  std::vector<std::size_t> block_groups_;
  /// Per bead block q: the lowest block whose candidates read q's beads (q itself if none below).
  std::vector<std::size_t> first_reader_;
  // The per-run entries below are written by their runs during a pass, each on a line of its
  // own (a shared line would go back and forth between the cores as the runs end).
  struct alignas(128) Deferred {
    std::size_t first = 0, last = 0;  // blocks of a run finished after all runs
  };
  std::vector<Deferred> deferred_;  // per thread run
  /// Where the pair kernel stores its result records, laid out for candidates_ and the force
  /// schedule's runs (layout_current_: for the candidates as they are).
  JSideLayout j_layout_;
  ISideLayout i_layout_;
  bool layout_current_ = false, result_rings_ = true, pair_tables_ = true;
  /// The halo of the force pass's runs (halo_planned_: planned for the layout as it is;
  /// halo_current_: and holding the thin list's histories of the last pass).
  HaloPlan halo_;
  bool halo_planned_ = false, halo_current_ = false;
  /// Lay-outs and halo plans of recent other runs of blocks, for the thin list as it is
  /// (measured at 4100 beads and 2 threads: 40-60 boundary moves per 4000 steps, each pass that
  /// laid out and planned anew about 140 us longer than the others, 4-5 % of the passes' time).
  LayoutCache layout_cache_;
  /// Keeps the current lay-out (and halo plan) in layout_cache_, then takes the one for
  /// `split` from it, or lays it out anew.
  void switch_layout(const std::vector<std::size_t>& split);
  HaloMode halo_mode_ = HaloMode::measured;
  HaloChoice halo_choice_;
  /// Per thread run, whether its ghost records hold this pass's beads: the pass whose export a
  /// thread took on (claimed) and the one whose export is complete (done). Any run may export
  /// another's beads if that run has not begun, so no run ever waits on one that is not running.
  struct alignas(128) GhostExport {
    std::atomic<std::uint64_t> claimed{0}, done{0};
  };
  std::unique_ptr<GhostExport[]> ghost_exports_;
  std::uint64_t pass_count_ = 0;
  /// Per thread run: its pair kernels that read the next runs' beads are done (this step).
  struct alignas(128) ReadsDone {
    std::atomic<bool> done{false};
  };
  std::unique_ptr<ReadsDone[]> reads_done_;
  struct alignas(128) RunTimes {
    double pair = 0, total = 0, halo = 0, ghosts = 0;  // [s], only with timing on
    double start = 0, end = 0;  // from the pass's start [s], only with a pass trace
  };
  std::vector<RunTimes> run_times_;  // per thread run
  bool timing_ = false;
  StepperTimers timers_;
  std::vector<ForcePassTime>* pass_trace_ = nullptr;
  ContactConstants constants_;
  ContactCandidates candidates_;  // derived from state_.pairs, see contacts.hpp
  // The beads' positions, velocities and spins during a run (the pair pass reads them here, see
  // pair_kernel.hpp); state_.particles has them at every return, list build and error.
  std::vector<PairBead> pair_beads_;
  // Positions when candidates_ was built, rounded to float (fourth entry 0): read only when
  // displacement_bound_ reaches a rebuild's threshold.
  std::vector<FloatRow> position_at_candidates_;
  Real candidate_rounding_ = 0;     // max |x - float(x)| over those positions [m]
  Real candidate_list_offset_ = 0;  // max distance from them to state_.position_at_build [m]
  Real displacement_bound_ = 0;     // >= max |x - x at candidates_' build| over the beads [m]
  std::vector<ContactCoefficients> wall_coefficients_;  // per bead
  // The state's BeadLoads as rows for the bead pass (sized per bead only when it has loads):
  // the external force, and a bit mask keeping the force components that are not held at zero.
  std::vector<Row> load_force_;
  std::vector<RowBits> load_keep_;
  bool record_contacts_ = false;
  ContactRecord record_;
  // Per-block partial results, reduced in block order (deterministic for any thread count).
  std::vector<Vec3> block_wall_force_[2];
  std::vector<Index> block_wall_contacts_[2];
  std::vector<Real> block_max_candidate_displacement_sq_, block_max_step_sq_;
  // Per block, the lowest bead bottom and highest bead top at the thin list's build, widened
  // by more than a bead moves before the next build: a block whose range lies between the walls
  // touches neither until then, and its bead updates skip the wall terms.
  struct WallReach {
    Real low, high;  ///< [m]
  };
  std::vector<WallReach> block_wall_reach_;
  // Per block and wall, whether a bead touched that wall at the last evaluation.
  std::vector<std::uint8_t> block_wall_held_[2];
  std::atomic<bool> fault_{false};
};

}  // namespace gs::dem
