#include "dem/stepper.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/tick_count.h>

#include <immintrin.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "core/threads.hpp"
#include "dem/contact/air_damping.hpp"
#include "dem/contact/contact_model.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/integrate/row.hpp"
#include "dem/integrate/velocity_verlet.hpp"
#include "dem/neighbor/contact_candidates.hpp"
#include "dem/neighbor/neighbor_list.hpp"
#include "dem/simd/pair_kernel.hpp"
#include "dem/simd/wall_kernel.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::dem {

namespace {

// Beads per block of the bead pass and its reductions (fixed, so that sums never depend on the
// thread count); also the unit of work of the pair pass, see for_each_block.
constexpr std::size_t kBeadBlock = 128;

std::size_t block_count(std::size_t n) {
  return (n + kBeadBlock - 1) / kBeadBlock;
}

/// Runs body(b, begin, end) for every block of beads, with the threads' share of the blocks
/// chosen by `schedule` (dem/block_schedule.hpp). Each parallel pass keeps its own schedule.
template <class F>
void for_each_block(std::size_t n, RunTeam& team, BlockSchedule& schedule, F&& body) {
  schedule.run(team, block_count(n),
               [&](std::size_t b) { body(b, b * kBeadBlock, std::min(n, (b + 1) * kBeadBlock)); });
}

/// Gathers the touching contacts of beads [begin, end) with the wall at height wall_y (inward
/// normal (0, n_y, 0), moving at wall_velocity) into `out` for the wall pass; `history` is the
/// beads' tangential histories against that wall (read only with friction).
template <bool Friction>
void gather_wall_contacts(WallBatch& out, const PairBead* beads, std::size_t begin, std::size_t end,
                          Real n_y, Real wall_y, const Vec3& wall_velocity,
                          const ContactCoefficients* coefficients, const Vec3* history) {
  std::size_t m = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const PairBead& bead = beads[k];
    const Real r = bead.radius;
    const Real overlap = r - n_y * (bead.position[1] - wall_y);
    if (!(overlap > 0)) continue;
    out.bead[m] = Index(k);
    out.overlap[m] = overlap;
    out.radius[m] = r;
    out.v_x[m] = bead.velocity[0] - wall_velocity.x();
    out.v_y[m] = bead.velocity[1] - wall_velocity.y();
    out.v_z[m] = bead.velocity[2] - wall_velocity.z();
    out.w_x[m] = bead.angular_velocity[0];
    out.w_y[m] = bead.angular_velocity[1];
    out.w_z[m] = bead.angular_velocity[2];
    out.normal[m] = coefficients[k].normal;
    out.damping[m] = coefficients[k].damping;
    if constexpr (Friction) {
      out.xi_x[m] = history[k].x();
      out.xi_y[m] = history[k].y();
      out.xi_z[m] = history[k].z();
    }
    ++m;
  }
  out.count = m;
}

/// A bound on the largest length of a block's vectors d (the beads' steps, or their displacements
/// since the thin list's build): the largest square of each axis is kept apart and the three are
/// summed once per block. Their sum bounds every |d|^2, and a bead pays one vector maximum
/// instead of a horizontal sum. Entry 3 of d is ignored.
struct LengthMax {
  Row axis_sq{};  ///< entries 0-2: max d_x^2, d_y^2, d_z^2 [m^2]
  [[gnu::always_inline]] void add(Row d) {
    const Row sq = d * d;
    axis_sq = sq > axis_sq ? sq : axis_sq;
  }
  Real bound_sq() const { return (axis_sq[0] + axis_sq[1]) + axis_sq[2]; }
};

/// The rounding of the displacement bound's own arithmetic (a sum, a product and a square root
/// per step, each within 2^-53 of exact), widened a thousandfold.
constexpr Real kBoundRounding = 1e-12;

/// A result record's two rows: lo = (force, torque.x), hi = (torque.y, torque.z, 0, 0).
[[gnu::always_inline]] inline void load_side(const SideResult& r, Row& lo, Row& hi) {
  const Real* record = reinterpret_cast<const Real*>(&r);
  std::memcpy(&lo, record, sizeof lo);
  hi = Row{record[4], record[5], 0.0, 0.0};
}

/// The longest step a bead may take: half the overlap range a contact accepts on the smallest
/// bead. Two beads closing by less than that range per step cannot cross it between two force
/// evaluations, so a contact is either felt or stops the run on its overlap; a longer step could
/// carry a bead through another unseen.
Real step_length_limit(const PairBead* beads, std::size_t n, Real overlap_limit) {
  Real r_min = HUGE_VAL;
  for (std::size_t k = 0; k < n; ++k) r_min = std::min(r_min, beads[k].radius);
  return 0.5 * overlap_limit * r_min;
}

/// Called only when the displacement bound says a step may have exceeded `limit`: the drift
/// moved each bead by dt |v| (its record holds the half-step velocity it drifted with), so this
/// is exact. Returns the first bead beyond the limit, or none.
[[gnu::cold]] std::optional<std::size_t> bead_stepping_beyond(const PairBead* beads, std::size_t n,
                                                              Real dt, Real limit) {
  for (std::size_t k = 0; k < n; ++k) {
    const Real* v = beads[k].velocity;
    if (!(dt * std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) <= limit)) return k;
  }
  return std::nullopt;
}

/// Copies the beads a run exports to its ghost records with streaming stores: the lines go out
/// of this core's cache without first taking them from the core that read them last pass.
void export_ghosts(PairBead* beads, std::size_t n, const RunHalo& h) {
  PairBead* ghost = beads + n + h.ghost_first;
  for (std::size_t q = 0; q < h.exported.size(); ++q) {
    const PairBead& from = beads[std::size_t(h.exported[q])];
#ifdef __AVX__
    _mm256_stream_pd(ghost[q].position, _mm256_load_pd(from.position));
    _mm256_stream_pd(ghost[q].velocity, _mm256_load_pd(from.velocity));
    _mm256_stream_pd(ghost[q].angular_velocity, _mm256_load_pd(from.angular_velocity));
#else
    ghost[q] = from;
#endif
  }
#ifdef __AVX__
  _mm_sfence();  // streaming stores are not ordered by the release that follows
#endif
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class ScopedTimer {
 public:
  ScopedTimer(bool on, double& sink) : on_(on), sink_(sink) {
    if (on_) start_ = tbb::tick_count::now();
  }
  ~ScopedTimer() {
    if (on_) sink_ += (tbb::tick_count::now() - start_).seconds();
  }

 private:
  bool on_;
  double& sink_;
  tbb::tick_count start_;
};

}  // namespace

Stepper::Stepper(DemState& state, int threads)
    : state_(state),
      threads_(std::clamp(threads, 1, max_worker_threads())),
      isa_(default_pair_kernel_isa()),
      arena_(threads_),
      team_(threads_),
      ghost_exports_(std::make_unique<GhostExport[]>(std::size_t(threads_))),
      reads_done_(std::make_unique<ReadsDone[]>(std::size_t(threads_))) {
  if (threads != threads_)
    throw InputError(msg("threads = ", threads, ": expected 1 to ", max_worker_threads(),
                         " (4 x the hardware threads)"));
}

void Stepper::set_pair_kernel_isa(PairKernelIsa isa) {
  if (!isa_available(isa))
    throw InputError(msg("the ", isa_name(isa), " pair kernel is not available in this build or on",
                         " this CPU; the widest here is ", isa_name(best_pair_kernel_isa())));
  isa_ = isa;
}

void Stepper::prepare() {
  DemState& s = state_;
  const std::size_t n = s.particles.size();
  if (s.settings.dt <= 0 || !std::isfinite(s.settings.dt))
    throw InputError(msg("dt = ", s.settings.dt, " s: the time step must be positive and finite"));
  if (s.settings.skin <= 0)
    throw InputError(msg("skin = ", s.settings.skin, " m: the Verlet skin must be positive"));
  if (!(s.settings.contact_skin > 0))
    throw InputError(msg("contact_skin = ", s.settings.contact_skin, " m: must be positive"));
  check_box_fits(s);
  if (s.wall_contacts.status[0].size() != n) s.wall_contacts.resize(n);
  const std::size_t blocks = block_count(n);
  for (int w = 0; w < 2; ++w) {
    block_wall_force_[w].assign(blocks, Vec3::Zero());
    block_wall_contacts_[w].assign(blocks, 0);
  }
  block_max_candidate_displacement_sq_.assign(blocks, 0);
  block_max_step_sq_.assign(blocks, 0);
  for (int w = 0; w < 2; ++w) {
    block_wall_held_[w].assign(blocks, 0);
    for (std::size_t k = 0; k < n; ++k)
      if (s.wall_contacts.status[w][k] != ContactStatus::open)
        block_wall_held_[w][k / kBeadBlock] = 1;
  }
  // The material may have changed since the last call: all derived constants are recomputed.
  constants_ = make_contact_constants(s.material);
  wall_coefficients_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    wall_coefficients_[k] =
        wall_coefficients(constants_, s.particles.radius[k], s.particles.mass[k]);
  if (!s.list_valid || s.position_at_build.size() != n) build_neighbor_list(s);
  if (!(constants_.friction > 0)) {
    // Without friction there is no tangential spring: a history left from an earlier run with
    // friction must not survive to be counted by energy() or reused if friction returns.
    std::fill(s.pairs.tangential_displacement.begin(), s.pairs.tangential_displacement.end(),
              Vec3::Zero());
    for (auto& h : s.wall_contacts.tangential_displacement)
      std::fill(h.begin(), h.end(), Vec3::Zero());
  }
  load_force_.clear();
  load_keep_.clear();
  if (!s.loads.empty()) {
    load_force_.assign(n, Row{});
    load_keep_.assign(n, RowBits{-1, -1, -1, -1});
    for (std::size_t k = 0; k < s.loads.external_force.size(); ++k)
      load_force_[k] = row(s.loads.external_force[k]);
    for (std::size_t k = 0; k < s.loads.zeroed_force_axes.size(); ++k)
      for (int a = 0; a < 3; ++a)
        if (s.loads.zeroed_force_axes[k] & (1u << a)) load_keep_[k][a] = 0;
  }
  refresh_pair_beads();
  rebuild_candidates();
}

void Stepper::refresh_pair_beads() {
  const Particles& p = state_.particles;
  pair_beads_.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    pack_pair_bead(pair_beads_[k], p.position[k], p.velocity[k], p.angular_velocity[k], p.radius[k],
                   p.inv_mass[k], p.inv_inertia[k]);
}

void Stepper::store_bead_state() {
  Particles& p = state_.particles;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const PairBead& b = pair_beads_[k];
    p.position[k] = Vec3(b.position);
    p.velocity[k] = Vec3(b.velocity);
    p.angular_velocity[k] = Vec3(b.angular_velocity);
  }
}

void Stepper::rebuild_candidates() {
  build_contact_candidates(state_, constants_, candidates_);
  // Bounds for the per-step checks, which measure |x - x_c| from x_c rounded to float: with
  // rounding error e = max |x_c - float(x_c)| and L = max |x_c - x_list| (x_list: positions at
  // the Verlet list's build), every bead has moved at most |x - float(x_c)| + e since this build
  // and at most that + L since the list's, by the triangle inequality.
  const Particles& p = state_.particles;
  position_at_candidates_.resize(p.size());
  Real rounding_sq = 0, list_offset_sq = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3f rounded = p.position[k].cast<float>();
    position_at_candidates_[k] = FloatRow{rounded.x(), rounded.y(), rounded.z(), 0.0f};
    rounding_sq = std::max(rounding_sq, (p.position[k] - rounded.cast<Real>()).squaredNorm());
    list_offset_sq =
        std::max(list_offset_sq, (p.position[k] - state_.position_at_build[k]).squaredNorm());
  }
  candidate_rounding_ = std::sqrt(rounding_sq);
  candidate_list_offset_ = std::sqrt(list_offset_sq);
  displacement_bound_ = 0;
  // Until the next build every bead stays within half the contact margin of where it is now
  // (run_model rebuilds first); the whole margin leaves the other half for rounding.
  const Real cover = state_.settings.contact_margin();
  block_wall_reach_.assign(block_count(p.size()), WallReach{HUGE_VAL, -HUGE_VAL});
  for (std::size_t k = 0; k < p.size(); ++k) {
    WallReach& reach = block_wall_reach_[k / kBeadBlock];
    const Real y = p.position[k].y(), r = p.radius[k];
    reach.low = std::min(reach.low, (y - r) - cover);
    reach.high = std::max(reach.high, (y + r) + cover);
  }
  block_groups_ = block_lane_groups(candidates_, p.size(), kBeadBlock);
  first_reader_ = first_readers(candidates_, block_groups_, kBeadBlock);
  layout_current_ = false;
  ++timers_.candidate_rebuilds;
}

Real Stepper::measured_displacement() {
  const FloatRow* const at_candidates = position_at_candidates_.data();
  for_each_block(
      state_.particles.size(), team_, measure_schedule_,
      [&](std::size_t b, std::size_t begin, std::size_t end) {
        LengthMax d;
        for (std::size_t k = begin; k < end; ++k)
          d.add(load_row(pair_beads_[k].position) - __builtin_convertvector(at_candidates[k], Row));
        block_max_candidate_displacement_sq_[b] = d.bound_sq();
      });
  ++timers_.displacement_measures;
  return std::sqrt(*std::max_element(block_max_candidate_displacement_sq_.begin(),
                                     block_max_candidate_displacement_sq_.end())) *
             (1 + kBoundRounding) +
         candidate_rounding_;
}

bool Stepper::moved_beyond_list(Real distance) const {
  const std::vector<Vec3>& at_build = state_.position_at_build;
  const Real limit_sq = distance * distance;
  for (std::size_t k = 0; k < at_build.size(); ++k)
    if ((Vec3(pair_beads_[k].position) - at_build[k]).squaredNorm() > limit_sq) return true;
  return false;
}

void Stepper::store_pair_history() {
  const CandidateLanes& l = candidates_.lanes;
  PairContacts& pairs = state_.pairs;
  for (std::size_t t = 0; t < candidates_.size(); ++t) {
    const Index k = candidates_.pair[t];
    pairs.tangential_displacement[k] = Vec3(l.xi_x[t], l.xi_y[t], l.xi_z[t]);
    pairs.status[k] = l.status[t];
  }
}

void Stepper::evaluate_forces() {
  const ModelVariant model = select_model(make_contact_constants(state_.material));
  arena_.execute([&] {
    prepare();
    std::visit(
        [&](auto m) {
          // The increment v_t dt is zero here, so the springs act with the history as given;
          // the kernels still project it onto the tangent plane and, at the Coulomb limit, cut
          // it back, which is kept out of the state: an evaluation takes no time step.
          const auto pair_history = state_.pairs.tangential_displacement;
          const auto wall_history_bottom = state_.wall_contacts.tangential_displacement[0];
          const auto wall_history_top = state_.wall_contacts.tangential_displacement[1];
          if (state_.loads.empty())
            compute_forces<decltype(m), false>(false, false, 0.0);
          else
            compute_forces<decltype(m), true>(false, false, 0.0);
          store_pair_history();  // the statuses of this evaluation are kept
          state_.pairs.tangential_displacement = pair_history;
          state_.wall_contacts.tangential_displacement[0] = wall_history_bottom;
          state_.wall_contacts.tangential_displacement[1] = wall_history_top;
        },
        model);
  });
  // No servo update here: a servo wall takes its first step at the state's velocity (as the
  // beads take theirs with the state's velocities); it chooses the next one after that step.
  state_.forces_valid = true;
}

std::int64_t Stepper::run(std::int64_t steps, const std::atomic<bool>* stop,
                          RunObserver* observer) {
  if (!state_.forces_valid) evaluate_forces();
  const ModelVariant model = select_model(make_contact_constants(state_.material));
  return arena_.execute([&] {
    prepare();
    return std::visit(
        [&](auto m) {
          // Chosen once per run, like the contact model: no per-bead test for absent loads.
          return state_.loads.empty() ? run_model<decltype(m), false>(steps, stop, observer)
                                      : run_model<decltype(m), true>(steps, stop, observer);
        },
        model);
  });
}

template <class Model, bool Loads>
std::int64_t Stepper::run_model(std::int64_t steps, const std::atomic<bool>* stop,
                                RunObserver* observer) {
  DemState& s = state_;
  Particles& p = s.particles;
  const std::size_t n = p.size();
  const Real dt = s.settings.dt;
  const Real half_skin = 0.5 * s.settings.skin, half_margin = 0.5 * s.settings.contact_margin();
  const Real step_limit = step_length_limit(pair_beads_.data(), n, s.settings.overlap_limit);
  std::int64_t done = 0;
  // The first half of step n+1 (kick and drift) only reads bead k's own force, so the bead pass
  // of step n does it while bead k is in cache; `drifted` says it has. The results are the same
  // bits as with a separate pass; only a run's first step has one.
  bool drifted = false;
  while (done < steps) {
    if (!drifted && stop && stop->load(std::memory_order_relaxed)) break;
    for (int w = 0; w < 2; ++w) advance_wall(s.walls[w], s.time, dt);
    if (!drifted) {
      ScopedTimer timer(timing_, timers_.integrate);
      for_each_block(n, team_, drift_schedule_,
                     [&](std::size_t b, std::size_t begin, std::size_t end) {
                       LengthMax step;
                       // The same row operations as the bead pass's drift, so that a run split in
                       // two gives the bits of one run.
                       for (std::size_t k = begin; k < end; ++k) {
                         PairBead& bead = pair_beads_[k];
                         Row x = load_row(bead.position), v = load_row(bead.velocity),
                             w = load_row(bead.angular_velocity);
                         const Row x_before = x;
                         half_kick_and_drift(x, v, w, row(p.force[k]), row(p.torque[k]), dt);
                         store_row(bead.position, x);
                         store_row(bead.velocity, v);
                         store_row(bead.angular_velocity, w);
                         step.add(x - x_before);
                       }
                       block_max_step_sq_[b] = step.bound_sq();
                     });
    }
    const Real step =
        std::sqrt(*std::max_element(block_max_step_sq_.begin(), block_max_step_sq_.end())) *
        (1 + kBoundRounding);
    // Checked before a list build, which would have to place such a bead in its grid. `step` is
    // within the rounding of a position (far below half the limit) of the longest dt |v|.
    if (step > 0.5 * step_limit)
      if (const auto k = bead_stepping_beyond(pair_beads_.data(), n, dt, step_limit)) {
        store_pair_history();
        store_bead_state();
        raise_step_length_error(*k, step_limit);
      }
    // No bead has moved further from its position at the candidates' build than the steps
    // since then summed (the triangle inequality). While that sum stays below what a rebuild
    // needs, the step reads no copy of those positions; past it, the displacement is measured
    // from them and the sum starts again there. Either decides only when the candidates are
    // rebuilt, which changes no bit.
    displacement_bound_ = (displacement_bound_ + step) * (1 + kBoundRounding);
    if (displacement_bound_ + candidate_list_offset_ > half_skin ||
        displacement_bound_ > half_margin) {
      const Real moved = displacement_bound_ = measured_displacement();
      // The bound decides when to look; the exact displacement since the list's build decides
      // the rebuild. That depends on the state alone (not on when the thin list was last built,
      // which a run boundary changes), so a run split in two, or resumed from a checkpoint,
      // rebuilds at the same steps as one run: a rebuild wraps beads into the box, which changes
      // the rounding of their pair geometry.
      if (moved + candidate_list_offset_ > half_skin && moved_beyond_list(half_skin)) {
        ScopedTimer timer(timing_, timers_.neighbor);
        store_pair_history();
        store_bead_state();
        build_neighbor_list(s);  // wraps x and z into the box: the records follow
        refresh_pair_beads();
        rebuild_candidates();
      } else if (moved > half_margin) {
        ScopedTimer timer(timing_, timers_.neighbor);
        store_pair_history();
        store_bead_state();
        rebuild_candidates();
      }
    }
    // A stop request seen here ends the run after this step; one seen later waits a step. A
    // step an observer samples ends as a run's last step would (no drift folded in), so that
    // the records then hold x, v and w of this step.
    const bool observed = observer && s.step + 1 == observer->next_step();
    const bool drift_next =
        done + 1 < steps && !observed && !(stop && stop->load(std::memory_order_relaxed));
    compute_forces<Model, Loads>(true, drift_next, dt);
    for (int w = 0; w < 2; ++w) update_servo(s.walls[w], w, s.box, dt);
    s.time += dt;
    ++s.step;
    ++done;
    drifted = drift_next;
    if (observed && !observer->observe(LiveState(s, pair_beads_.data(), candidates_))) break;
  }
  store_pair_history();
  store_bead_state();
  return done;
}

void Stepper::switch_layout(const std::vector<std::size_t>& split) {
  if (!layout_current_) {
    layout_cache_.clear();  // laid out for other candidates
  } else {
    RunsLayout kept;
    kept.j = std::move(j_layout_);
    kept.i = std::move(i_layout_);
    if (halo_planned_) kept.halo = std::move(halo_);
    kept.halo_planned = halo_planned_;
    kept.last_use = pass_count_;
    layout_cache_.keep(std::move(kept));
  }
  layout_current_ = true;
  if (std::optional<RunsLayout> cached = layout_cache_.take(split)) {
    j_layout_ = std::move(cached->j);
    i_layout_ = std::move(cached->i);
    halo_planned_ = cached->halo_planned;
    if (halo_planned_) halo_ = std::move(cached->halo);
    ++timers_.layout_reuses;
    return;
  }
  const std::size_t n = state_.particles.size();
  lay_out_j_side(j_layout_, candidates_, first_reader_, n, kBeadBlock, split, result_rings_);
  lay_out_i_side(i_layout_, candidates_, block_groups_, first_reader_, j_layout_, n, kBeadBlock,
                 result_rings_);
  halo_planned_ = false;
  ++timers_.layouts;
}

template <class Model, bool Loads>
void Stepper::compute_forces(bool second_half_kick, bool drift_next, Real history_dt) {
  DemState& s = state_;
  Particles& p = s.particles;
  ContactCandidates& cand = candidates_;
  const std::size_t n = p.size();
  const ContactConstants& c = constants_;
  const Real dt = s.settings.dt;
  const Real overlap_limit = s.settings.overlap_limit;

  // One pass over the blocks of beads, each thread over its run of blocks in order: block b's
  // lane groups of candidates (i in b, j > i) go through the pair kernel, which stores each
  // candidate's force and torques (dem/simd/pair_kernel.hpp), then block b's beads sum theirs in
  // a fixed order, touch the walls, take their kicks and drift. Doing both while the block's
  // results and beads are in cache, rather than as two passes over everything, was measured
  // +5 % at 1 thread. It is safe because a candidate never reads a bead below its block: once
  // the pair kernel has passed block b, nothing in the run reads b's beads again. Across runs,
  // either each run reads the others' beads as ghost records and evaluates again the candidates
  // it shares with them (the halo, halo_plan.hpp, where measured faster: halo_choice.hpp), or
  // the first blocks of a run whose beads earlier runs read (as j partners) wait for those runs'
  // kernels (the other two branches below). Because a record is read soon after it is written,
  // the records live in rings per run (i_side_layout.hpp, j_side_layout.hpp), laid out again
  // when the candidates or the runs change.
  const std::size_t blocks = block_count(n);
  // Only a run's last evaluation is recorded, and only on request (an output step). Its result
  // records stay at their slots for contact_report, so it runs without the halo.
  const bool record = record_contacts_ && !drift_next;
  const bool multi_run = !record && threads_ > 1 && blocks > 1;
  const bool measured = halo_mode_ == HaloMode::measured || halo_mode_ == HaloMode::compared;
  const bool halo =
      multi_run && (halo_mode_ == HaloMode::always || (measured && halo_choice_.next()));
  // The halo adds work to the runs next to a boundary, so the two ways balance their runs apart:
  // each keeps its own schedule, and a measurement compares them each balanced.
  BlockSchedule& schedule = halo ? halo_schedule_ : force_schedule_;
  const std::vector<std::size_t>& split = schedule.next_split(blocks, threads_);
  const auto layout_start = std::chrono::steady_clock::now();
  const std::int64_t plans_before = timers_.layouts + timers_.halo_plans;
  if (!layout_current_ || split != j_layout_.split) {
    switch_layout(split);
    cand.lanes.j_side.resize(j_layout_.records);
    cand.lanes.i_side.resize(i_layout_.records);
    halo_current_ = false;
  }
  if (halo && !halo_current_) {
    if (halo_planned_) {
      refresh_halo_history(halo_, cand.lanes);
      ++timers_.halo_refreshes;
    } else {
      plan_halo(halo_, cand, block_groups_, j_layout_, i_layout_.records, n, kBeadBlock);
      halo_planned_ = true;
      ++timers_.halo_plans;
    }
    pair_beads_.resize(n + halo_.ghosts);
    cand.lanes.j_side.resize(std::max(j_layout_.records, halo_.records));
    cand.lanes.i_side.resize(std::max(i_layout_.records, halo_.i_records));
    halo_current_ = true;
    timers_.halo_entries = halo_.evaluated_twice;
    timers_.halo_ghosts = halo_.ghosts;
  }
  if (timing_) timers_.layout += seconds_since(layout_start);
  // A pass without the halo leaves the halo's copies of the histories behind.
  if (!halo) halo_current_ = false;
  const std::uint64_t pass = ++pass_count_;
  PairKernelArgs pair_args =
      pair_kernel_args(c, history_dt, overlap_limit, pair_beads_.data(), cand.lanes);
  if (!record) pair_args.j_slot = j_layout_.record.data();
  if (halo) {
    pair_args.i = halo_.kernel_i.data();
    pair_args.j = halo_.kernel_j.data();
    pair_args.j_slot = halo_.kernel_j_record.data();
  }
  // Where the bead updates of block q read their i-side records: slot e at base[e & mask].
  struct Records {
    SideResult* base;
    Index mask;
  };
  // And their j-side records: slot e at base[e - shift]; in_ring: the far records are copied in.
  struct JRecords {
    SideResult* base;
    Index shift;
    bool in_ring;
  };
  const auto j_records = [&](int run, std::size_t q) {
    if (record) return JRecords{cand.lanes.j_side.data(), 0, false};
    return JRecords{cand.lanes.j_side.data() + j_layout_.base_of(run, q),
                    j_layout_.shift_of(run, q), j_layout_.in_ring(run, q)};
  };
  const auto i_records = [&](std::size_t writer) {
    if (record) return Records{cand.lanes.i_side.data(), Index(-1)};
    return Records{cand.lanes.i_side.data() + i_layout_.base[writer], i_layout_.mask[writer]};
  };
  // With the halo, the i sides of a run's beads from another run's lane group are the halo's.
  const auto i_lower_records = [&](std::size_t b) {
    const std::size_t writer = i_layout_.lower_writer[b];
    if (!halo || j_layout_.run_of[writer] == j_layout_.run_of[b]) return i_records(writer);
    // Slot e's record is entry straddle_entry + (e - straddle_slot) of the halo's, which lie
    // past every slot.
    const RunHalo& h = halo_.runs[std::size_t(j_layout_.run_of[b])];
    return Records{cand.lanes.i_side.data() + (h.i_side_first + std::size_t(h.straddle_entry) -
                                               std::size_t(h.straddle_slot)),
                   Index(-1)};
  };
  if (!pair_tables_) pair_args.pair_code = nullptr;
  const PairPass pair_pass = pair_pass_for<Model>(isa_, pair_args.pair_code != nullptr);
  const WallPass wall_pass = wall_pass_for<Model>(isa_);
  static_assert(WallBatch::kBeads == kBeadBlock, "a wall batch holds one block's contacts");
  WallLawArgs wall_args[2];
  for (int side = 0; side < 2; ++side)
    wall_args[side] = WallLawArgs{history_dt, c.shear_to_normal,  c.tangential_damping_ratio,
                                  c.friction, c.rolling_friction, inward_normal_y(side)};
  const Vec3 wall_velocity[2] = {Vec3(s.walls[0].velocity_x, s.walls[0].velocity_y, 0),
                                 Vec3(s.walls[1].velocity_x, s.walls[1].velocity_y, 0)};
  const auto pair_block = [&](std::size_t b) {
    const std::size_t begin = block_groups_[b], end = block_groups_[b + 1];
    const Records i_ring = i_records(b);
    if (i_ring.mask == -1) return pair_pass(pair_args, begin, end);
    // One kernel call per stretch of the block's groups between two wraps of its ring.
    const std::size_t mask = std::size_t(i_ring.mask);
    PairKernelArgs args = pair_args;
    bool fault = false;
    for (std::size_t t = begin; t < end;) {
      const std::size_t stretch_end = std::min(end, (t | mask) + 1);
      args.i_side = i_ring.base + (t & mask);
      args.i_side_first = t;
      fault |= pair_pass(args, t, stretch_end);
      t = stretch_end;
    }
    return fault;
  };
  const bool gravity = s.settings.gravity != Vec3::Zero();
  if (record) {
    record_.contact_force.assign(n, Vec3::Zero());
    record_.contact_torque.assign(n, Vec3::Zero());
    for (int side = 0; side < 2; ++side) {
      record_.wall_force[side].assign(n, Vec3::Zero());
      record_.wall_torque[side].assign(n, Vec3::Zero());
    }
  }
  record_.valid = false;
  // walls: std::true_type where a bead of the block may touch a wall (may_touch_walls); the
  // loop of the other blocks is compiled without the wall terms. Everything the loop reads
  // through a capture or a member is read once, before it: its stores to the state (a status
  // byte may alias anything) would otherwise make the compiler reload them for every bead.
  const auto bead_block = [&](auto walls, std::size_t b, bool drift, JRecords j_records) {
    constexpr bool kWalls = decltype(walls)::value;
    const std::size_t begin = b * kBeadBlock, end = std::min(n, begin + kBeadBlock);
    Vec3 wall_force[2] = {Vec3::Zero(), Vec3::Zero()};
    Index wall_contacts[2] = {0, 0};
    bool wall_held[2] = {false, false};
    LengthMax step;
    // The block's i-side records below its own lane groups are where the kernel below put them.
    const Index own_groups = Index(block_groups_[b]);
    const Records i_lower = i_lower_records(b), i_own = i_records(b);
    const SideResult* j_side = j_records.base;
    const Index j_shift = j_records.shift;
    const Index* const first_of = cand.first_of.data();
    const Index* const as_j_start = cand.as_j_start.data();
    PairBead* const beads = pair_beads_.data();
    const Real wall_y[2] = {s.walls[bottom].y, s.walls[top].y};
    const Real air_damping = c.air_damping;
    const bool kick = second_half_kick, recorded = record, heavy = gravity;
    // The block's touching wall contacts go through the wall pass a lane group at a time
    // (simd/wall_batch.hpp); the loop below takes their results bead by bead, in bead order.
    WallBatch batch[2];
    std::size_t next_contact[2] = {0, 0};
    if constexpr (kWalls)
      for (int side = 0; side < 2; ++side) {
        gather_wall_contacts<Model::has_friction>(
            batch[side], beads, begin, end, inward_normal_y(side), wall_y[side],
            wall_velocity[side], wall_coefficients_.data(),
            s.wall_contacts.tangential_displacement[side].data());
        if (batch[side].count > 0) {
          batch[side].pad();
          wall_pass(wall_args[side], batch[side]);
        }
      }
    for (std::size_t k = begin; k < end; ++k) {
      // Each component summed in a fixed order: the i sides in list order, then the j sides
      // subtracted (an open candidate's stored +0 changes no bit). lo = (F, T.x), hi = (T.y,
      // T.z, unused).
      Row lo{}, hi{};
      for (Index e = first_of[k]; e < first_of[k + 1]; ++e) {
        Row a, c;
        const Records& i_side = e < own_groups ? i_lower : i_own;
        load_side(i_side.base[e & i_side.mask], a, c);
        lo += a;
        hi += c;
      }
      for (Index e = as_j_start[k]; e < as_j_start[k + 1]; ++e) {
        Row a, c;
        load_side(j_side[e - j_shift], a, c);
        lo -= a;
        hi -= c;
      }
      Row f = xyz(lo), t = Row{lo[3], hi[0], hi[1], 0.0};
      // During a run the bead's state lives in its record: rows x, r | v, 1/m | w, 1/I.
      PairBead& bead = beads[k];
      Row x = load_row(bead.position), v = load_row(bead.velocity),
          w = load_row(bead.angular_velocity);
      bool wall_fault = false;
      if constexpr (kWalls) {
        const Real r = x[3];
        for (int side = 0; side < 2; ++side) {
          const WallBatch& contacts = batch[side];
          std::size_t& e = next_contact[side];
          Vec3& xi = s.wall_contacts.tangential_displacement[side][k];
          if (e < contacts.count && std::size_t(contacts.bead[e]) == k) {
            const Vec3 force(contacts.force_x[e], contacts.force_y[e], contacts.force_z[e]);
            const Vec3 torque(contacts.torque_x[e], contacts.torque_y[e], contacts.torque_z[e]);
            if constexpr (Model::has_friction)
              xi = Vec3(contacts.xi_x[e], contacts.xi_y[e], contacts.xi_z[e]);
            if (recorded) {
              record_.wall_force[side][k] = force;
              record_.wall_torque[side][k] = torque;
            }
            f += row(force);
            t += row(torque);
            wall_force[side] -= force;
            ++wall_contacts[side];
            s.wall_contacts.status[side][k] =
                contacts.slipping[e] ? ContactStatus::slipping : ContactStatus::sticking;
            wall_held[side] = true;
            if (contacts.overlap[e] > overlap_limit * r) wall_fault = true;
            ++e;
          } else if (s.wall_contacts.status[side][k] != ContactStatus::open) {
            // Most beads are away from the walls: write only on the transition to open
            // (an open contact's history is already zero).
            if constexpr (Model::has_friction) xi.setZero();
            s.wall_contacts.status[side][k] = ContactStatus::open;
          }
        }
      }
      const Row f_contact = f;
      f += air_damping_force(air_damping, v);
      // Adding a zero gravity force would change no bit (f is never -0).
      if (heavy) f += row(p.mass[k] * s.settings.gravity);
      if constexpr (Loads) {
        f += load_force_[k];
        f = keep(f, load_keep_[k]);  // fix setforce: the held components are +0
      }
      if (kick) half_kick(v, w, f, t, dt);
      // One test for all values: a sum is finite only if every term is (an overflow of the sum
      // would need magnitudes near 1e308, far outside any physical state).
      const bool finite = all_finite(x + v + w);
      const bool bead_fault = wall_fault || !finite || x[1] < wall_y[0] || x[1] > wall_y[1];
      if (bead_fault) fault_.store(true, std::memory_order_relaxed);
      // Only a run's last step needs them (the next run's first kick, observables), and an
      // error report.
      if (!drift || bead_fault) {
        p.force[k] = vec3(f);
        p.torque[k] = vec3(t);
        if (recorded) {
          record_.contact_force[k] = vec3(f_contact);
          record_.contact_torque[k] = vec3(t);
        }
      }
      // A faulty bead keeps the state its fault was found in, for the error report.
      if (drift && !bead_fault) {
        const Row x_before = x;
        half_kick_and_drift(x, v, w, f, t, dt);
        step.add(x - x_before);
      }
      store_row(bead.position, x);
      store_row(bead.velocity, v);
      store_row(bead.angular_velocity, w);
    }
    if (drift) block_max_step_sq_[b] = step.bound_sq();
    for (int side = 0; side < 2; ++side) {
      block_wall_force_[side][b] = wall_force[side];
      block_wall_contacts_[side][b] = wall_contacts[side];
      if constexpr (kWalls) block_wall_held_[side][b] = wall_held[side];
    }
  };
  // A block needs the wall terms where a bead may touch a wall now (block_wall_reach_) or held
  // a wall contact at the last evaluation, which may have to be opened.
  const auto update_block = [&](std::size_t b, bool drift, JRecords j_records) {
    if (j_records.in_ring && !j_layout_.far_first.empty()) {
      // The far records the kernels left at their slots (j_side_layout.hpp).
      const SideResult* at_slots = cand.lanes.j_side.data();
      for (std::size_t f = j_layout_.far_first[b]; f < j_layout_.far_first[b + 1]; ++f) {
        const Index e = j_layout_.far_slot[f];
        j_records.base[e - j_records.shift] = at_slots[e];
      }
    }
    const bool may_touch_walls = block_wall_reach_[b].low < s.walls[bottom].y ||
                                 block_wall_reach_[b].high > s.walls[top].y ||
                                 block_wall_held_[bottom][b] || block_wall_held_[top][b];
    if (may_touch_walls)
      bead_block(std::true_type{}, b, drift, j_records);
    else
      bead_block(std::false_type{}, b, drift, j_records);
  };
  deferred_.assign(std::size_t(threads_), Deferred{});
  run_times_.assign(std::size_t(threads_), RunTimes{});
  {
    ScopedTimer timer(timing_, timers_.forces);
    for (int r = 0; r < threads_; ++r) reads_done_[std::size_t(r)].done.store(false);
    schedule.run_ranges(team_, blocks, [&](int run, std::size_t first, std::size_t last) {
      std::atomic<bool>& reads_done = reads_done_[std::size_t(run)].done;
      bool drift = drift_next;
      // Summed locally and stored once, at the run's end: the record is read by the thread that
      // reduces the pass, so a write per block would move its line between the cores.
      RunTimes times;
      const auto run_start = std::chrono::steady_clock::now();
      if (pass_trace_)
        times.start = std::chrono::duration<double>(run_start - layout_start).count();
      const auto pair_step = [&](std::size_t b) {
        bool pair_fault;
        if (timing_) {
          const auto pair_start = std::chrono::steady_clock::now();
          pair_fault = pair_block(b);
          times.pair += seconds_since(pair_start);
        } else {
          pair_fault = pair_block(b);
        }
        if (pair_fault) fault_.store(true, std::memory_order_relaxed);
        // A fault of the pair kernel is reported on the state it was found in: no more drift
        // in this run (blocks already drifted stay so).
        if (fault_.load(std::memory_order_relaxed)) drift = false;
      };
      if (halo) {
        // Every run's ghosts hold the beads as they are at the pass start, before any run
        // updates them; then this run evaluates again the candidates of other runs with a bead
        // of its own, and goes up, updating each block right after its kernel: no other run
        // reads its beads or their records during the pass.
        const std::size_t self = std::size_t(run);
        const RunHalo& own = halo_.runs[self];
        const auto ensure_exported = [&](std::size_t r) {
          GhostExport& e = ghost_exports_[r];
          std::uint64_t seen = e.claimed.load(std::memory_order_relaxed);
          if (seen != pass && e.claimed.compare_exchange_strong(seen, pass)) {
            export_ghosts(pair_beads_.data(), n, halo_.runs[r]);
            e.done.store(pass, std::memory_order_release);
            return;
          }
          while (e.done.load(std::memory_order_acquire) != pass) _mm_pause();
        };
        const auto timed = [&](double& sink, auto&& work) {
          if (!timing_) return work();
          const auto start = std::chrono::steady_clock::now();
          work();
          sink += seconds_since(start);
        };
        timed(times.ghosts, [&] { ensure_exported(self); });
        bool ghosts_ready = false;
        const auto ensure_ghosts = [&] {
          timed(times.ghosts, [&] {
            for (const int r : own.reads_from) ensure_exported(std::size_t(r));
          });
          ghosts_ready = true;
        };
        if (own.lanes.padded_size() > 0) {
          ensure_ghosts();
          PairKernelArgs args = pair_kernel_args(c, history_dt, overlap_limit, pair_beads_.data(),
                                                 halo_.runs[self].lanes);
          args.i_side = cand.lanes.i_side.data() + own.i_side_first;
          args.j_side = cand.lanes.j_side.data();
          if (!pair_tables_) args.pair_code = nullptr;
          timed(times.halo, [&] {
            if (pair_pass(args, 0, own.lanes.padded_size()))
              fault_.store(true, std::memory_order_relaxed);
          });
          if (fault_.load(std::memory_order_relaxed)) drift = false;
        }
        for (std::size_t b = first; b < last; ++b) {
          if (!ghosts_ready && b >= own.first_ghost_reader) ensure_ghosts();
          pair_step(b);
          update_block(b, drift, j_records(run, b));
        }
      } else if (run == 0 && last < blocks) {
        // The first of several runs goes down from its top block, so that its kernels that read
        // the next run's beads come first and that run need not wait for them (below). A
        // block's beads are updated as soon as every kernel that reads them is done.
        const std::size_t last_reader_above = first_reader_[last];
        if (last_reader_above >= last) reads_done.store(true, std::memory_order_release);
        std::size_t updated = last;  // blocks [updated, last) are
        for (std::size_t b = last; b-- > first;) {
          pair_step(b);
          if (b == last_reader_above) reads_done.store(true, std::memory_order_release);
          while (updated > first && first_reader_[updated - 1] >= b) {
            --updated;
            update_block(updated, drift, j_records(run, updated));
          }
        }
        deferred_[0] = Deferred{};
      } else {
        // Blocks [first, wait) hold beads that runs before this one read (a contiguous range: a
        // kernel reads a contiguous range of blocks from its own up): they are updated at the
        // end, here if those runs are done reading them by then, else after all runs.
        const std::size_t wait = j_layout_.waiting_end[std::size_t(run)];
        for (std::size_t b = first; b < last; ++b) {
          pair_step(b);
          if (b >= wait) update_block(b, drift, j_records(run, b));
        }
        reads_done.store(true, std::memory_order_release);
        bool earlier_done = true;
        for (int r = 0; r < run && earlier_done; ++r)
          earlier_done = reads_done_[std::size_t(r)].done.load(std::memory_order_acquire);
        if (earlier_done) {
          const bool drift_waiting = drift && !fault_.load(std::memory_order_relaxed);
          for (std::size_t b = first; b < wait; ++b)
            update_block(b, drift_waiting, j_records(run, b));
          deferred_[std::size_t(run)] = Deferred{};
        } else {
          deferred_[std::size_t(run)] = Deferred{first, wait};
        }
      }
      if (timing_ || pass_trace_) {
        times.total = seconds_since(run_start);
        if (pass_trace_) times.end = seconds_since(layout_start);
        run_times_[std::size_t(run)] = times;
      }
    });
    const bool drift = drift_next && !fault_.load(std::memory_order_relaxed);
    std::vector<std::pair<int, std::size_t>> waiting;  // (run, block)
    for (int r = 0; r < threads_; ++r)
      for (std::size_t b = deferred_[std::size_t(r)].first; b < deferred_[std::size_t(r)].last; ++b)
        waiting.emplace_back(r, b);
    if (!waiting.empty())
      tbb::parallel_for(std::size_t(0), waiting.size(), [&](std::size_t q) {
        const auto [run, b] = waiting[q];
        update_block(b, drift, j_records(run, b));
      });
    if (multi_run) {
      ++timers_.multi_run_passes;
      if (halo) ++timers_.halo_passes;
      // From before the lay-out and the halo's plan, which the halo makes more costly.
      if (measured) halo_choice_.record(seconds_since(layout_start));
    }
    if (pass_trace_) {
      ForcePassTime& t = pass_trace_->emplace_back();
      t.seconds = seconds_since(layout_start);
      t.laid_out = timers_.layouts + timers_.halo_plans != plans_before;
      t.halo = halo;
      // One thread runs the whole pass as run 0.
      const std::size_t runs = split.size() - 1;
      for (std::size_t r = 0; r < runs; ++r) {
        t.run_start.push_back(run_times_[r].start);
        t.run_end.push_back(run_times_[r].end);
      }
    }
  }
  if (timing_)
    for (const RunTimes& r : run_times_) {
      timers_.pair_kernel_thread += r.pair;
      timers_.halo_thread += r.halo;
      timers_.ghost_thread += r.ghosts;
      timers_.force_runs_thread += r.total;
    }
  for (int side = 0; side < 2; ++side) {
    Vec3 total = Vec3::Zero();
    Index contacts = 0;
    for (std::size_t b = 0; b < block_count(n); ++b) {
      total += block_wall_force_[side][b];
      contacts += block_wall_contacts_[side][b];
    }
    s.walls[side].force = total;
    s.walls[side].contacts = contacts;
  }
  record_.valid = record;
  if (fault_.exchange(false)) {
    store_pair_history();
    store_bead_state();
    raise_numerical_error();
  }
}
void Stepper::raise_step_length_error(std::size_t k, Real limit) const {
  const DemState& s = state_;
  const Particles& p = s.particles;
  const Real speed = p.velocity[k].norm();
  throw NumericalError(msg("step ", s.step + 1, " (t = ", s.time + s.settings.dt, " s): bead ", k,
                           " (id ", p.id[k], "): displacement in one step is ",
                           speed * s.settings.dt, " m (speed ", speed, " m/s), above the limit ",
                           limit, " m (half of overlap_limit x the smallest radius): it could pass",
                           " through another bead unseen; the time step may be too large or the",
                           " bead's velocity unphysical"));
}

void Stepper::raise_numerical_error() const {
  const DemState& s = state_;
  const Particles& p = s.particles;
  const std::string where = msg("step ", s.step + 1, " (t = ", s.time + s.settings.dt, " s): ");
  auto bead = [&](std::size_t k) { return msg("bead ", k, " (id ", p.id[k], ")"); };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::pair<const char*, const Vec3*> fields[] = {
        {"position", &p.position[k]},
        {"velocity", &p.velocity[k]},
        {"angular_velocity", &p.angular_velocity[k]},
        {"force", &p.force[k]}};
    for (const auto& [name, value] : fields)
      if (!value->allFinite())
        throw NumericalError(msg(where, bead(k), ": ", name, " is not finite (", value->x(), ", ",
                                 value->y(), ", ", value->z(), ")"));
    const Real y = p.position[k].y();
    if (y < s.walls[0].y)
      throw NumericalError(msg(where, bead(k), ": position.y = ", y,
                               " m is below the bottom wall at y = ", s.walls[0].y, " m"));
    if (y > s.walls[1].y)
      throw NumericalError(msg(where, bead(k), ": position.y = ", y,
                               " m is above the top wall at y = ", s.walls[1].y, " m"));
    for (int side = 0; side < 2; ++side) {
      const Real overlap = p.radius[k] - inward_normal_y(side) * (y - s.walls[side].y);
      if (overlap > s.settings.overlap_limit * p.radius[k])
        throw NumericalError(msg(where, bead(k), ": overlap with the ",
                                 side == 0 ? "bottom" : "top", " wall is ", overlap,
                                 " m = ", overlap / p.radius[k], " of its radius, above the limit ",
                                 s.settings.overlap_limit, " (settings.overlap_limit)"));
    }
  }
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Index i = s.pairs.i[k], j = s.pairs.j[k];
    const Real overlap =
        p.radius[i] + p.radius[j] - s.box.minimum_image(p.position[i] - p.position[j]).norm();
    const Real r_min = std::min(p.radius[i], p.radius[j]);
    if (overlap > s.settings.overlap_limit * r_min)
      throw NumericalError(msg(where, bead(i), ": overlap with ", bead(j), " is ", overlap,
                               " m = ", overlap / r_min, " of the smaller radius, above the limit ",
                               s.settings.overlap_limit,
                               " (settings.overlap_limit); the time step may be too large"));
  }
  throw NumericalError(msg(where, "numerical fault flagged but not found on rescan"));
}

}  // namespace gs::dem
