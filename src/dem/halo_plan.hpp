#pragma once
// Newton off across thread runs: what each run of a multi-thread force pass copies and computes
// twice so that, during the pass, no core reads a line another core writes.
//
// In the force pass (stepper.cpp) a run's kernels read the beads of the next run's first blocks
// (the j partners of its top beads) and write the j-side records of those candidates, which that
// run's bead updates then read. Each such line changes core twice a step, one demand miss at a
// time inside the kernels, and the next run must hold back its first blocks' updates until the
// reading run is done with them. On a host whose two vCPUs sit far apart (a cache line's round
// trip of 300-400 ns) that boundary costs more than the work it splits.
//
// With the halo, as LIGGGHTS' ghosts with `newton off`:
//  * every run copies the beads other runs read (its exported beads, state at the pass start) to
//    ghost records past the n beads, with streaming stores, once at the start of the pass; the
//    kernels then read another run's bead only as its ghost (kernel_i, kernel_j);
//  * a candidate evaluated by one run that has a bead of another run is evaluated again by that
//    other run (its RunHalo lanes, inputs and tangential history copied from the thin list), which
//    keeps only the records of its own beads; the first run writes the j-side record of another
//    run's bead to its own scratch records instead (kernel_j_record).
// A candidate's results depend only on its inputs and history, never on its lane or its group,
// so both copies compute the same bits and both histories stay the same; the thin list's is the
// one stored. The sums per bead read the same records in the same order as without the halo: the
// bits of a step do not change.

#include <cstddef>
#include <vector>

#include "core/types.hpp"
#include "dem/j_side_layout.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

/// What one thread run adds to the pass.
struct RunHalo {
  /// The candidates of other runs' lane groups that have a bead of this run, in slot order, as
  /// lanes of their own: i and j are this run's beads or ghost records, j_slot is the candidate's
  /// j-side record where j is this run's bead and this run's scratch otherwise, and i_side takes
  /// the i-side results. Padding entries are inert on this run's first bead.
  CandidateLanes lanes;
  std::vector<Index> slot;  ///< per entry: the candidate's slot in the thin list
  /// The halo's i-side results go to records i_side_first + q of the pass's i-side array, past
  /// the layout's. Those of this run's beads that other runs' kernels compute (the lane group
  /// straddling the run's first block, which belongs to the block below) are entries
  /// straddle_entry + (t - straddle_slot) for their slots t.
  std::size_t i_side_first = 0;
  Index straddle_slot = 0, straddle_entry = 0;
  /// This run's beads that other runs read, in bead order: bead exported[q] is copied to ghost
  /// record n + ghost_first + q at the start of every pass.
  std::vector<Index> exported;
  std::size_t ghost_first = 0;
  /// The runs whose ghost records this run's kernels or halo read, and the run's first block
  /// whose kernel reads one (the run's end if none): the ghosts must be there before the halo's
  /// evaluation, if the run has a halo, else before that block's kernel.
  std::vector<int> reads_from;
  std::size_t first_ghost_reader = 0;
};

struct HaloPlan {
  /// Scratch j-side records per run (768 bytes, so two runs' scratch never share a line).
  static constexpr std::size_t kScratchRecords = 16;

  std::vector<RunHalo> runs;
  /// The thin list's i, j and j-side record per candidate as the runs' kernels read them: a bead
  /// of another run than the evaluating one as its ghost record, the j-side record of another
  /// run's bead as the evaluating run's scratch.
  std::vector<Index> kernel_i, kernel_j, kernel_j_record;
  std::size_t ghosts = 0;         ///< ghost records after the n beads
  std::size_t scratch_first = 0;  ///< run r's scratch: j-side records scratch_first + r * 16 ...
  std::size_t records = 0;        ///< j-side records the pass needs: the layout's and the scratch
  std::size_t i_records =
      0;  ///< i-side records the pass needs: the layout's and those of the halos
  std::size_t evaluated_twice = 0;  ///< candidates in the runs' halos (for reports)
};

/// Plans the halo of candidates `c` of n beads in blocks of `block` beads, block b's lane groups
/// [block_groups[b], block_groups[b + 1]), for the runs and records of layout `j` and an i-side
/// layout of `i_records` records.
void plan_halo(HaloPlan& out, const ContactCandidates& c,
               const std::vector<std::size_t>& block_groups, const JSideLayout& j,
               std::size_t i_records, std::size_t n, std::size_t block);

/// Takes the tangential histories and statuses of every run's halo entries again from the
/// thin list `l`, for a plan made earlier for the same candidates and runs: the histories are
/// all that a pass changes in a halo, and a pass without the halo leaves them behind.
void refresh_halo_history(HaloPlan& plan, const CandidateLanes& l);

}  // namespace gs::dem
