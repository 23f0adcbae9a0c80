// JSideLayout and ISideLayout: the ring window in closed form on a chain of beads, and every
// record read back intact when the force pass's order of writes and reads is played through the
// layouts.

#include "dem/i_side_layout.hpp"
#include "dem/j_side_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "candidate_chain.hpp"

namespace gs::dem {
namespace {

using fixture::Chain;
using fixture::kBlock;

TEST(ResultLayout, WindowIsTheRecordsFromABlockToTheFarthestBeadReadUpToIt) {
  // Bead k reads k + 1, k + 2 and k + 5, three candidates per bead, six per block. Block b's
  // last lane group may hold block b + 1's candidates too (block 2's groups end at 24, after
  // those of beads 6 and 7), so the kernels up to block b read up to bead 2b + 8, in block
  // b + 4: the live beads are 2b .. 2b + 9, and beads from 5 on have three j-side slots each,
  // hence 10 x 3 = 30.
  const Chain chain(40, {1, 2, 5});
  EXPECT_EQ(live_record_window(chain.c.as_j_start, chain.first_reader, chain.n, kBlock), 30u);
  JSideLayout layout;
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, {0, chain.blocks});
  // The window in whole cache lines of records (4), and the longest block's 6 records of slack
  // (rounded up to 8) for the blocks that straddle the ring's end.
  EXPECT_EQ(layout.ring_size, 32u);
  EXPECT_EQ(layout.far_records(), 0u);
  EXPECT_EQ(layout.records, chain.c.lanes.padded_size() + 40);
  // Asked for none, or when the ring and its slack would be as long as the list, every record
  // keeps its slot.
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, {0, chain.blocks}, false);
  EXPECT_EQ(layout.ring_size, 0u);
  EXPECT_EQ(layout.record, chain.c.lanes.j_slot);
  // One run going up updates each block after its kernel: live are a block's six records and
  // the rest of the last lane group its kernel writes, at most 12 (block 2: records 12 to 23),
  // so a ring of 16.
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, {0, chain.blocks});
  ISideLayout i_layout;
  lay_out_i_side(i_layout, chain.c, chain.groups, chain.first_reader, layout, chain.n, kBlock);
  EXPECT_EQ(i_layout.ring_size, std::vector<std::size_t>{16});
  EXPECT_EQ(i_layout.records, chain.c.lanes.padded_size() + 16);
  const Chain wide(12, {1, 2, 5});
  lay_out_j_side(layout, wide.c, wide.first_reader, wide.n, kBlock, {0, wide.blocks});
  EXPECT_EQ(layout.ring_size, 0u);
}

/// Plays the stepper's force pass through the layouts: run 0 goes down from its top block when
/// there are several runs, the others up, one block of each run in turn (as if concurrent);
/// a block's beads are updated once every kernel reading them is done, a run's waiting blocks
/// after all runs. Every read must find the record its candidate wrote, on both sides.
/// `j` is left with the j-side layout.
void expect_records_survive(const Chain& chain, const std::vector<std::size_t>& split,
                            JSideLayout& j) {
  SCOPED_TRACE(::testing::Message() << "runs " << split.size() - 1 << ", first split " << split[1]);
  ISideLayout i;
  lay_out_j_side(j, chain.c, chain.first_reader, chain.n, kBlock, split);
  lay_out_i_side(i, chain.c, chain.groups, chain.first_reader, j, chain.n, kBlock);
  ASSERT_GT(j.ring_size, 0u);
  const ContactCandidates& c = chain.c;
  const std::size_t runs = split.size() - 1;
  for (std::size_t r = 0; r < runs; ++r)
    if (split[r + 1] - split[r] > 4) {
      ASSERT_GT(i.ring_size[r], 0u) << "run " << r;
    }
  std::vector<long> j_memory(j.records, -1), i_memory(i.records, -1);
  const auto write_block = [&](std::size_t b) {
    for (std::size_t t = chain.groups[b]; t < chain.groups[b + 1]; ++t) {
      i_memory[i.base[b] + (t & std::size_t(i.mask[b]))] = long(t);
      if (t < c.size()) j_memory[std::size_t(j.record[t])] = long(t);
    }
  };
  const auto read_block = [&](int run, std::size_t q) {
    const std::size_t base = j.base_of(run, q);
    const Index shift = j.shift_of(run, q);
    if (j.in_ring(run, q) && !j.far_first.empty())
      for (std::size_t f = j.far_first[q]; f < j.far_first[q + 1]; ++f)
        j_memory[base + std::size_t(j.far_slot[f] - shift)] = j_memory[std::size_t(j.far_slot[f])];
    for (std::size_t k = q * kBlock; k < std::min(chain.n, (q + 1) * kBlock); ++k) {
      for (Index e = c.as_j_start[k]; e < c.as_j_start[k + 1]; ++e)
        ASSERT_EQ(j_memory[base + std::size_t(e - shift)], c.as_j[std::size_t(e)])
            << "bead " << k << ", j slot " << e;
      for (Index e = c.first_of[k]; e < c.first_of[k + 1]; ++e) {
        const std::size_t w = std::size_t(e) < chain.groups[q] ? i.lower_writer[q] : q;
        ASSERT_EQ(i_memory[i.base[w] + std::size_t(e & i.mask[w])], e)
            << "bead " << k << ", i slot " << e;
      }
    }
  };
  std::vector<std::size_t> next(runs), updated(runs);
  for (std::size_t r = 0; r < runs; ++r) {
    next[r] = r == 0 && runs > 1 ? split[1] : split[r];
    updated[r] = split[r + 1];
  }
  for (bool busy = true; busy;) {
    busy = false;
    for (std::size_t r = 0; r < runs; ++r) {
      if (r == 0 && runs > 1) {
        if (next[0] == split[0]) continue;
        const std::size_t b = --next[0];
        write_block(b);
        while (updated[0] > split[0] && chain.first_reader[updated[0] - 1] >= b)
          read_block(0, --updated[0]);
      } else {
        if (next[r] == split[r + 1]) continue;
        const std::size_t b = next[r]++;
        write_block(b);
        if (b >= j.waiting_end[r]) read_block(int(r), b);
      }
      busy = true;
    }
  }
  for (std::size_t r = 1; r < runs; ++r)
    for (std::size_t q = split[r]; q < j.waiting_end[r]; ++q) read_block(int(r), q);
}
void expect_records_survive(const Chain& chain, const std::vector<std::size_t>& split) {
  JSideLayout j;
  expect_records_survive(chain, split, j);
}

TEST(ResultLayout, EveryRecordIsReadAsWrittenForAnySplit) {
  const Chain chain(80, {1, 2, 5, 7});
  expect_records_survive(chain, {0, chain.blocks});
  for (std::size_t s = 1; s < chain.blocks; s += 3)
    expect_records_survive(chain, {0, s, chain.blocks});
  expect_records_survive(chain, {0, 9, 13, chain.blocks});
  expect_records_survive(chain, {0, 20, 22, 30, chain.blocks});
}

// A few candidates reaching far above the rest (a layered packing's pairs across the periodic
// seam of its cell order) would set the window alone: in one run they become far records, kept
// at their slots and copied into the ring at their j's update. With several runs there are none.
TEST(ResultLayout, FarReachingCandidatesLeaveTheRingInOneRun) {
  // Reach 1 and 2 (up to one block of 2 beads above the kernel's), and bead 20 with bead 150:
  // one candidate of 797, 0.13 %, 65 blocks above its kernel.
  const Chain chain(400, {1, 2}, {{20, 150}});
  JSideLayout one, two, even_one;
  expect_records_survive(chain, {0, chain.blocks}, one);
  EXPECT_EQ(one.far_records(), 1u);
  EXPECT_EQ(one.far_first[76] - one.far_first[75], 1u);  // bead 150 is in block 75
  EXPECT_EQ(one.record[std::size_t(chain.c.first_of[21]) - 1], one.far_slot[0]);  // at its slot
  // Without it, the kernels up to block 10 read up to bead 150 (block 75): beads 20 to 151 with
  // two j-side records each, and bead 150's third, 265. With it, a few blocks of four records
  // (a lane group of 8 candidates spans two blocks, so block b's kernel may read block b + 3).
  EXPECT_EQ(live_record_window(chain.c.as_j_start, chain.first_reader, chain.n, kBlock), 265u);
  EXPECT_LE(one.ring_size, 20u);
  expect_records_survive(chain, {0, 40, chain.blocks}, two);
  EXPECT_EQ(two.far_records(), 0u);
  EXPECT_GE(two.ring_size, 265u);
  // Reach alone: the farthest candidates are 1/3 of the list, none far.
  const Chain even(200, {1, 2, 5});
  expect_records_survive(even, {0, even.blocks}, even_one);
  EXPECT_EQ(even_one.far_records(), 0u);
}

}  // namespace
}  // namespace gs::dem
