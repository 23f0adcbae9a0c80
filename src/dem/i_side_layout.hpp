#pragma once
// Where the pair pass stores the i-side result records (SideResult, contacts.hpp) in one step.
//
// The kernel of block b writes the records of its lane groups in list order, and the bead
// updates read them back: in a run that goes up, right after the block's kernel (its own update
// follows it); in the first of several runs, which goes down, about two layers of beads later,
// once every kernel reading the block's beads is done. Either way only a window of the
// list's records is live at once, so each run keeps them in a ring (record t at ring position
// t mod R, R a power of two no smaller than the run's window and a multiple of a lane group),
// which stays in cache instead of streaming the whole list's records out to memory and back.
//
// A record's place is chosen by the kernel that writes it: a lane group straddling two blocks
// belongs to the lower block's kernel, so the first records of a block may lie where the
// block below put its own. Records read by a run's waiting blocks (JSideLayout::waiting_end:
// updated after the earlier runs' kernels, so outside any window) keep their slots, and so do
// all of a recorded evaluation's (contact_report reads them after the pass); like the j-side
// layout this changes only where records are kept, never a bit of the step.

#include <cstddef>
#include <vector>

#include "core/types.hpp"
#include "dem/j_side_layout.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem {

struct ISideLayout {
  /// Per block b: its kernel writes candidate t's record at base[b] + (t & mask[b]) (mask -1:
  /// at its slot t).
  std::vector<std::size_t> base;
  std::vector<Index> mask;
  /// Per block q: the kernel that wrote q's records below its own lane groups (q if none).
  std::vector<std::size_t> lower_writer;
  std::vector<std::size_t> ring_size;  ///< per run; 0 without a ring
  /// Records the i-side array needs: the candidates' slots (padded), then the rings.
  std::size_t records = 0;
};

/// Lays out `out` for candidates `c` of n beads in blocks of `block` beads, block b's lane groups
/// being [block_groups[b], block_groups[b + 1]), in the runs and waiting blocks of `j` (laid out
/// for the same candidates). Rings are used where `rings` asks for them and they are smaller
/// than the thin list.
void lay_out_i_side(ISideLayout& out, const ContactCandidates& c,
                    const std::vector<std::size_t>& block_groups, const FirstReaders& first_reader,
                    const JSideLayout& j, std::size_t n, std::size_t block, bool rings = true);

}  // namespace gs::dem
