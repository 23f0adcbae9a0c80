#include "dem/j_side_layout.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace gs::dem {

std::vector<std::size_t> block_lane_groups(const ContactCandidates& c, std::size_t n,
                                           std::size_t block) {
  constexpr std::size_t kLanes = CandidateLanes::kLanes;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<std::size_t> groups(blocks + 1);
  for (std::size_t b = 0; b < blocks; ++b)
    groups[b] = (std::size_t(c.first_of[b * block]) + kLanes - 1) / kLanes * kLanes;
  groups[blocks] = c.lanes.padded_size();
  return groups;
}

FirstReaders first_readers(const ContactCandidates& c, const std::vector<std::size_t>& groups,
                           std::size_t block) {
  const std::size_t blocks = groups.size() - 1;
  const CandidateLanes& lanes = c.lanes;
  FirstReaders first_reader(blocks + 1);
  for (std::size_t q = 0; q <= blocks; ++q) first_reader[q] = q;
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t reach = b + 1;  // a block always reads its own beads
    for (std::size_t t = groups[b]; t < groups[b + 1]; ++t)
      reach = std::max(reach, std::size_t(std::max(lanes.i[t], lanes.j[t])) / block + 1);
    for (std::size_t q = b; q < reach; ++q) first_reader[q] = std::min(first_reader[q], b);
  }
  return first_reader;
}

std::size_t live_record_window(const std::vector<Index>& offsets, const FirstReaders& first_reader,
                               std::size_t n, std::size_t block) {
  const std::size_t blocks = (n + block - 1) / block;
  // reach[b]: one past the highest block whose lowest reader is b.
  std::vector<std::size_t> reach(blocks, 0);
  for (std::size_t q = 0; q < blocks; ++q)
    reach[first_reader[q]] = std::max(reach[first_reader[q]], q + 1);
  std::size_t upto = 0, window = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    upto = std::max({upto, reach[b], b + 1});
    const std::size_t first_slot = std::size_t(offsets[b * block]);
    const std::size_t end_slot = std::size_t(offsets[std::min(n, upto * block)]);
    window = std::max(window, end_slot - first_slot);
  }
  return window;
}

void lay_out_j_side(JSideLayout& out, const ContactCandidates& c, const FirstReaders& first_reader,
                    std::size_t n, std::size_t block, const std::vector<std::size_t>& split,
                    bool rings) {
  const CandidateLanes& lanes = c.lanes;
  const std::size_t runs = split.size() - 1, candidates = c.size();
  const std::size_t padded = lanes.padded_size();
  GS_ASSERT(split.front() == 0 && split.back() == (n + block - 1) / block,
            "lay_out_j_side: the runs must cover the blocks");
  out.split = split;
  out.waiting_end.assign(runs, 0);
  out.run_of.resize(split.back());
  for (std::size_t t = 0; t < runs; ++t) {
    std::size_t wait = split[t];
    while (t > 0 && wait < split[t + 1] && first_reader[wait] < split[t]) ++wait;
    out.waiting_end[t] = wait;
    for (std::size_t q = split[t]; q < split[t + 1]; ++q) out.run_of[q] = int(t);
  }
  std::size_t ring = 1;
  const std::size_t window =
      rings ? live_record_window(c.as_j_start, first_reader, n, block) : candidates;
  while (ring < window) ring <<= 1;
  out.record.resize(padded);
  if (ring >= candidates) {
    // No ring would be reused within a step: every record keeps its slot.
    out.ring_mask = -1;
    out.ring_size = 0;
    out.ring_base.assign(runs, 0);
    std::copy(lanes.j_slot.begin(), lanes.j_slot.end(), out.record.begin());
    out.records = padded;
    return;
  }
  out.ring_mask = Index(ring - 1);
  out.ring_size = ring;
  out.ring_base.resize(runs);
  for (std::size_t t = 0; t < runs; ++t) out.ring_base[t] = padded + t * ring;
  out.records = padded + runs * ring;
  for (std::size_t t = 0; t < padded; ++t) {
    const Index slot = lanes.j_slot[t];
    if (t >= candidates) {
      out.record[t] = slot;  // the inert padding writes past the real slots, read by no one
      continue;
    }
    const std::size_t q = std::size_t(lanes.j[t]) / block;
    const int run = out.run_of[q];
    out.record[t] = Index(out.base_of(run, q)) + (slot & out.mask_of(run, q));
  }
}

}  // namespace gs::dem
