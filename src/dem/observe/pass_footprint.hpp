#pragma once
// The data one force pass reads or writes, in bytes: what decides whether a step's data is still
// in the caches at the next step. Past the last level's share that a core gets, every step
// fetches it again from memory, and the speed per bead falls (benchmarks/liggghts/README.md,
// "What limits the speed per bead past 50,000 beads").

#include <cstddef>

namespace gs::dem {

class Stepper;

struct PassFootprint {
  /// Per bead: its pass record (PairBead) and the two offsets of its candidates (as i and as j).
  /// Its position at the candidates' build is read only on the steps that measure displacements
  /// (StepperTimers::displacement_measures), and is not counted.
  std::size_t beads = 0;
  /// Per candidate, the arrays the pair pass streams: i, j, image, constants (a code or four
  /// doubles), tangential history (with friction), status and where its j-side result goes.
  std::size_t candidates = 0;
  /// The result records live at once: every run's rings (or the whole list's records where a
  /// run has none) and the far records.
  std::size_t results = 0;

  std::size_t total() const { return beads + candidates + results; }
};

/// The footprint of `stepper`'s last force pass (its layouts and thin list as they are).
PassFootprint pass_footprint(const Stepper& stepper);

}  // namespace gs::dem
