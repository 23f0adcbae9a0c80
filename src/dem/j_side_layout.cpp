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

namespace {

/// first_readers counting only the candidates t with !skip[t] (skip empty: all of them).
FirstReaders first_readers_except(const ContactCandidates& c,
                                  const std::vector<std::size_t>& groups, std::size_t block,
                                  const std::vector<char>& skip) {
  const std::size_t blocks = groups.size() - 1;
  const CandidateLanes& lanes = c.lanes;
  FirstReaders first_reader(blocks + 1);
  for (std::size_t q = 0; q <= blocks; ++q) first_reader[q] = q;
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t reach = b + 1;  // a block always reads its own beads
    for (std::size_t t = groups[b]; t < groups[b + 1]; ++t)
      if (t >= skip.size() || !skip[t])
        reach = std::max(reach, std::size_t(std::max(lanes.i[t], lanes.j[t])) / block + 1);
    for (std::size_t q = b; q < reach; ++q) first_reader[q] = std::min(first_reader[q], b);
  }
  return first_reader;
}

/// The share of a single run's candidates that may be far records (j_side_layout.hpp).
constexpr std::size_t kFarPerCent = 1;

/// Flags in `far` (per candidate) those whose j reaches farthest above their kernel's block,
/// at most kFarPerCent of them, and returns the first readers that the others give.
FirstReaders flag_far_records(std::vector<char>& far, const ContactCandidates& c, std::size_t n,
                              std::size_t block) {
  const CandidateLanes& lanes = c.lanes;
  const std::size_t candidates = c.size();
  const std::vector<std::size_t> groups = block_lane_groups(c, n, block);
  const std::size_t blocks = groups.size() - 1;
  // reach[t]: how many blocks above its kernel's candidate t's j lies.
  std::vector<std::size_t> reach(candidates), count(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t t = groups[b]; t < std::min(groups[b + 1], candidates); ++t) {
      reach[t] = std::size_t(lanes.j[t]) / block - b;
      ++count[reach[t]];
    }
  // The smallest limit with at most kFarPerCent of the candidates beyond it.
  std::size_t limit = blocks, beyond = 0;
  while (limit > 0 && (beyond + count[limit]) * 100 <= candidates * kFarPerCent)
    beyond += count[limit--];
  far.assign(candidates, 0);
  for (std::size_t t = 0; t < candidates; ++t) far[t] = reach[t] > limit;
  return first_readers_except(c, groups, block, far);
}

}  // namespace

FirstReaders first_readers(const ContactCandidates& c, const std::vector<std::size_t>& groups,
                           std::size_t block) {
  return first_readers_except(c, groups, block, {});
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
  const std::size_t padded = lanes.padded_size(), blocks = split.back();
  GS_ASSERT(split.front() == 0 && blocks == (n + block - 1) / block,
            "lay_out_j_side: the runs must cover the blocks");
  out.split = split;
  out.waiting_end.assign(runs, 0);
  out.run_of.resize(blocks);
  for (std::size_t t = 0; t < runs; ++t) {
    std::size_t wait = split[t];
    while (t > 0 && wait < split[t + 1] && first_reader[wait] < split[t]) ++wait;
    out.waiting_end[t] = wait;
    for (std::size_t q = split[t]; q < split[t + 1]; ++q) out.run_of[q] = int(t);
  }
  out.record.resize(padded);
  out.far_first.clear();
  out.far_slot.clear();
  std::vector<char> far;
  std::size_t window = candidates;
  if (rings) {
    window = live_record_window(c.as_j_start, first_reader, n, block);
    if (runs == 1) {
      const std::size_t near =
          live_record_window(c.as_j_start, flag_far_records(far, c, n, block), n, block);
      // Far records cost a copy each; worth it only where they shrink the ring.
      if (4 * near <= 3 * window)
        window = near;
      else
        far.clear();
    }
  }
  // A multiple of a cache line's records, so that the rings of two runs share no line; the
  // longest block's records of slack for the blocks that straddle the ring's end.
  const std::size_t ring = (window + 3) / 4 * 4;
  std::size_t longest = 0;
  for (std::size_t q = 0; q < blocks; ++q)
    longest = std::max(
        longest, std::size_t(c.as_j_start[std::min(n, (q + 1) * block)] - c.as_j_start[q * block]));
  if (ring + longest >= candidates) {
    // No ring would be reused within a step: every record keeps its slot.
    out.ring_size = 0;
    out.ring_base.assign(runs, 0);
    out.shift.clear();
    std::copy(lanes.j_slot.begin(), lanes.j_slot.end(), out.record.begin());
    out.records = padded;
    return;
  }
  out.ring_size = ring;
  out.shift.resize(blocks);
  for (std::size_t q = 0; q < blocks; ++q) {
    const std::size_t first = std::size_t(c.as_j_start[q * block]);
    out.shift[q] = Index(first - first % ring);
  }
  const std::size_t per_run = (ring + longest + 3) / 4 * 4;
  out.ring_base.resize(runs);
  for (std::size_t t = 0; t < runs; ++t) out.ring_base[t] = padded + t * per_run;
  out.records = padded + runs * per_run;
  if (!far.empty()) {
    out.far_first.assign(blocks + 1, 0);
    for (std::size_t t = 0; t < candidates; ++t)
      if (far[t]) ++out.far_first[std::size_t(lanes.j[t]) / block + 1];
    for (std::size_t q = 0; q < blocks; ++q) out.far_first[q + 1] += out.far_first[q];
    out.far_slot.resize(out.far_first[blocks]);
    std::vector<std::size_t> next(out.far_first.begin(), out.far_first.end() - 1);
    for (std::size_t t = 0; t < candidates; ++t)
      if (far[t]) out.far_slot[next[std::size_t(lanes.j[t]) / block]++] = lanes.j_slot[t];
  }
  for (std::size_t t = 0; t < padded; ++t) {
    const Index slot = lanes.j_slot[t];
    if (t >= candidates || (!far.empty() && far[t])) {
      // At its slot: a far record, or the inert padding, which writes past the real slots and
      // is read by no one.
      out.record[t] = slot;
      continue;
    }
    const std::size_t q = std::size_t(lanes.j[t]) / block;
    const int run = out.run_of[q];
    out.record[t] = Index(out.base_of(run, q)) + slot - out.shift_of(run, q);
  }
}

}  // namespace gs::dem
