#pragma once
// Where the pair pass stores the j-side result records (SideResult, contacts.hpp) in one step.
//
// In j's order the records of all candidates fill an array as long as the thin list. The pair
// kernel writes a record when it passes the candidate's i, and the bead pass reads it when it
// updates j, a few layers of beads later. Past the caches (65,600 beads: 8 MB of records) every
// record goes out to memory and comes back. Yet within one thread run only a window of them is
// live at once: a kernel reads beads at most a few layers above its own, and a block's beads are
// updated (their records read) as soon as the kernels that read them are done (the stepper's
// force pass). So each run keeps its records in a ring of R records, R no smaller than the
// widest window, that stays in cache. Block q's records, slots [e0, e1), lie together at ring
// positions (e0 mod R) + (s - e0): past the ring's end where they straddle it (the ring has the
// longest block's records of slack), so that a bead update reads slot s at s - shift[q] without
// a wrap. Live blocks are consecutive, and their records, at most R, make consecutive arcs of a
// circle of R positions: no two live records share a place.
//
// The window is set by the candidates whose j lies farthest above their kernel's block. In a
// layered packing those are few: the pairs across the periodic seam of the layers' cell order,
// whose j is up to a layer further on than any other pair's. Left in the ring they double it
// (65,600 beads over 4 x 4 cm: 31,800 records, 1.5 MB, past a 1 MB L2 cache). So in a single run
// the 1 % of candidates that reach farthest are far records: the kernel writes them at their
// slots, outside the ring, and the update of j's block copies them into its ring positions
// before it sums them (65,600 beads: 1,350 far records, 0.8 %, and a ring of 17,340 records).
//
// Two kinds of records keep their slot in the full array:
//
//  * those of a run's first blocks that earlier runs read: they wait for those runs' kernels,
//    which run concurrently, so their lifetime is not the window's;
//  * every record of a recorded evaluation, which contact_report reads after the pass
//    (the stepper then writes with the candidates' own j_slot).
//
// With several runs there are no far records: the first run goes down and updates a block only
// once its lowest reader is done, so a far reader would hold the block's other records live
// past the window.
//
// The layout changes only where records are stored, never what is stored or the order of any
// sum: the bits of a step are the same with the rings as without.

#include <cstddef>
#include <vector>

#include "core/types.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

struct JSideLayout {
  /// Ring positions per run (R), 0 without rings (every record at its slot).
  std::size_t ring_size = 0;
  /// The thread runs' blocks it is laid out for: run t has blocks [split[t], split[t + 1]).
  std::vector<std::size_t> split;
  /// Per run: its blocks [split[t], waiting_end[t]) are read by earlier runs (at their slots).
  std::vector<std::size_t> waiting_end;
  std::vector<int> run_of;             ///< per block: the run it belongs to
  std::vector<std::size_t> ring_base;  ///< per run: its ring's first record
  /// Per block with rings: its slots s are at ring position s - shift[q] of its run's ring.
  std::vector<Index> shift;
  /// Per candidate (padded size): the record the pair kernel writes.
  std::vector<Index> record;
  /// Far records, by the block of their j: block q's are at slots far_slot[far_first[q]] ..
  /// far_slot[far_first[q + 1] - 1], to be copied to q's ring positions before its update
  /// (empty without far records).
  std::vector<std::size_t> far_first;
  std::vector<Index> far_slot;
  /// Records the j-side array needs: the candidates' slots (padded), then the rings.
  std::size_t records = 0;

  /// Where block q of run `run`'s bead updates read their records: slot s at
  /// base_of(run, q) + s - shift_of(run, q).
  std::size_t base_of(int run, std::size_t q) const {
    return in_ring(run, q) ? ring_base[std::size_t(run)] : 0;
  }
  Index shift_of(int run, std::size_t q) const { return in_ring(run, q) ? shift[q] : 0; }
  /// Whether block q's records are in its run's ring (else at their slots).
  bool in_ring(int run, std::size_t q) const {
    return ring_size > 0 && q >= waiting_end[std::size_t(run)];
  }
  std::size_t far_records() const { return far_slot.size(); }
};

/// Per block q of `block` beads: the lowest block whose candidates read q's beads (q if none
/// below), as the stepper's force pass orders its updates by it.
using FirstReaders = std::vector<std::size_t>;

/// Block b's lane groups of candidates are [groups[b], groups[b + 1]) (size blocks + 1): from the
/// one after the group holding the last candidate of the beads below b. A group that straddles
/// two blocks goes to the lower one, so that a block's beads have all their i-side records once
/// its groups are done.
std::vector<std::size_t> block_lane_groups(const ContactCandidates& c, std::size_t n,
                                           std::size_t block);

/// The first readers of every block (size blocks + 1, the last entry its own index): block b's
/// groups read the beads i and j of their candidates.
FirstReaders first_readers(const ContactCandidates& c, const std::vector<std::size_t>& groups,
                           std::size_t block);

/// The widest range of per-bead records live at once in a run over blocks in either direction,
/// bead k's records being [offsets[k], offsets[k + 1]) (as_j_start for the j sides, first_of for
/// the i sides): while the kernels of block b run, the records live are at most those of beads
/// from b's first to the last bead any block up to b reads.
std::size_t live_record_window(const std::vector<Index>& offsets, const FirstReaders& first_reader,
                               std::size_t n, std::size_t block);

/// Lays out `out` for candidates `c` of n beads in blocks of `block` beads, run boundaries
/// `split` (split.front() == 0, split.back() the block count). Rings are used where `rings` asks
/// for them and they are smaller than the thin list.
void lay_out_j_side(JSideLayout& out, const ContactCandidates& c, const FirstReaders& first_reader,
                    std::size_t n, std::size_t block, const std::vector<std::size_t>& split,
                    bool rings = true);

}  // namespace gs::dem
