#include "dem/i_side_layout.hpp"

#include <algorithm>

namespace gs::dem {

void lay_out_i_side(ISideLayout& out, const ContactCandidates& c,
                    const std::vector<std::size_t>& block_groups, const FirstReaders& first_reader,
                    const JSideLayout& j, std::size_t n, std::size_t block, bool rings) {
  const std::size_t blocks = block_groups.size() - 1, runs = j.split.size() - 1;
  const std::size_t padded = c.lanes.padded_size(), candidates = c.size();
  constexpr std::size_t kLanes = CandidateLanes::kLanes;
  out.base.assign(blocks, 0);
  out.mask.assign(blocks, -1);
  out.lower_writer.resize(blocks);
  out.ring_size.assign(runs, 0);
  out.records = padded;
  // A kernel keeps its records at their slots where a waiting block, or another run, reads any.
  std::vector<bool> keep(blocks, false);
  for (std::size_t q = 0, below = blocks; q < blocks; ++q) {
    out.lower_writer[q] = below == blocks ? q : below;
    if (block_groups[q] < block_groups[q + 1]) below = q;
    const std::size_t w = out.lower_writer[q];
    const bool waiting = q < j.waiting_end[std::size_t(j.run_of[q])];
    if (waiting) keep[q] = true;
    if (w != q && (waiting || j.run_of[w] != j.run_of[q])) keep[w] = true;
  }
  if (!rings) return;
  for (std::size_t r = 0; r < runs; ++r) {
    // A run going up updates a block right after its kernel: live are the records from the
    // block's first to the end of its lane groups. The first of several runs goes down.
    std::size_t window = 0;
    if (r == 0 && runs > 1) {
      window = live_record_window(c.first_of, first_reader, n, block) + kLanes;
    } else {
      for (std::size_t b = j.split[r]; b < j.split[r + 1]; ++b)
        window =
            std::max(window, block_groups[b + 1] - std::size_t(c.first_of[std::min(n, b * block)]));
    }
    std::size_t ring = kLanes;
    while (ring < window) ring <<= 1;
    if (ring >= candidates) continue;
    out.ring_size[r] = ring;
    for (std::size_t b = j.split[r]; b < j.split[r + 1]; ++b)
      if (!keep[b]) {
        out.base[b] = out.records;
        out.mask[b] = Index(ring - 1);
      }
    out.records += ring;
  }
}

}  // namespace gs::dem
