#pragma once
// Observers that sample a run from inside Stepper::run, on the live state, without the run
// returning, writing its bead records back and re-entering at every sample.

#include <cstdint>

#include "dem/simd/pair_kernel_args.hpp"
#include "dem/state/contacts.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// The state as an observer sees it after a step. Beads' positions, velocities and spins are read
/// from the stepper's records (DemState::particles holds them only between runs); pair contact
/// statuses from the thin list. Everything else (walls and their forces, wall contacts, masses,
/// radii, time, step) is read from the DemState, which is current.
class LiveState {
 public:
  LiveState(const DemState& state, const PairBead* beads, const ContactCandidates& candidates)
      : state_(state), beads_(beads), candidates_(candidates) {}

  const DemState& state() const { return state_; }
  std::size_t size() const { return state_.particles.size(); }
  Vec3 position(std::size_t k) const { return Vec3(beads_[k].position); }
  Vec3 velocity(std::size_t k) const { return Vec3(beads_[k].velocity); }
  Vec3 angular_velocity(std::size_t k) const { return Vec3(beads_[k].angular_velocity); }

  /// Calls f(i, j, status) for every bead pair that may touch (the others are open), in list
  /// order.
  template <class F>
  void for_each_pair(F&& f) const {
    const CandidateLanes& l = candidates_.lanes;
    for (std::size_t t = 0; t < candidates_.size(); ++t) f(l.i[t], l.j[t], l.status[t]);
  }

 private:
  const DemState& state_;
  const PairBead* beads_;
  const ContactCandidates& candidates_;
};

/// Sampled by Stepper::run after chosen steps. The step it names is computed without the next
/// step's drift folded in (as a run's last step is), so that observing never changes a bit of the
/// trajectory against a run split at the same steps.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// The value of DemState::step after which observe() is called next (a value not ahead of the
  /// current step is never reached).
  virtual std::int64_t next_step() const = 0;
  /// Sees the state after that step; returning false ends the run there.
  virtual bool observe(const LiveState& live) = 0;
};

}  // namespace gs::dem
