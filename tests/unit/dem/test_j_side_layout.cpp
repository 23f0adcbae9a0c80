// JSideLayout: the ring window in closed form on a chain of beads, and every record read back
// intact when the force pass's order of writes and reads is played through the layout.

#include "dem/j_side_layout.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace gs::dem {
namespace {

constexpr std::size_t kBlock = 2;

/// A chain of n beads in which bead k has the candidates (k, k + d) for every d in `reach`
/// (where k + d < n), in (i, j) order, with the j-side slots and first readers the stepper
/// derives from such a list.
struct Chain {
  ContactCandidates c;
  FirstReaders first_reader;
  std::size_t n = 0, blocks = 0;

  Chain(std::size_t beads, const std::vector<std::size_t>& reach) : n(beads) {
    blocks = (n + kBlock - 1) / kBlock;
    c.first_of.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t d : reach)
        if (k + d < n) {
          c.pair.push_back(Index(c.pair.size()));
          c.j.push_back(Index(k + d));
          c.lanes.i.push_back(Index(k));
          c.lanes.j.push_back(Index(k + d));
        }
      c.first_of[k + 1] = Index(c.j.size());
    }
    const std::size_t m = c.j.size();
    c.as_j_start.assign(n + 1, 0);
    for (Index j : c.j) ++c.as_j_start[std::size_t(j) + 1];
    for (std::size_t q = 0; q < n; ++q) c.as_j_start[q + 1] += c.as_j_start[q];
    c.as_j.resize(m);
    std::vector<Index> fill(c.as_j_start.begin(), c.as_j_start.end() - 1);
    for (std::size_t t = 0; t < m; ++t) c.as_j[std::size_t(fill[std::size_t(c.j[t])]++)] = Index(t);
    c.lanes.j_slot.resize(m);
    for (std::size_t e = 0; e < m; ++e) c.lanes.j_slot[std::size_t(c.as_j[e])] = Index(e);
    first_reader.resize(blocks + 1);
    for (std::size_t q = 0; q <= blocks; ++q) first_reader[q] = q;
    for (std::size_t t = 0; t < m; ++t) {
      const std::size_t b = std::size_t(c.lanes.i[t]) / kBlock, q = std::size_t(c.j[t]) / kBlock;
      for (std::size_t r = b; r <= q; ++r) first_reader[r] = std::min(first_reader[r], b);
    }
  }
};

TEST(JSideLayout, WindowIsTheSlotsFromABlockToTheFarthestBeadReadUpToIt) {
  // Bead k reads k + 1, k + 2 and k + 5: the kernels up to block b (beads 2b, 2b + 1) read up to
  // bead 2b + 6, in block b + 3, so the live beads are 2b .. 2b + 7; beads from 5 on have three
  // j-side slots each, hence 8 x 3 = 24.
  const Chain chain(40, {1, 2, 5});
  EXPECT_EQ(j_side_window(chain.c, chain.first_reader, chain.n, kBlock), 24u);
  JSideLayout layout;
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, {0, chain.blocks});
  EXPECT_EQ(layout.ring_size, 32u);
  EXPECT_EQ(layout.ring_mask, 31);
  EXPECT_EQ(layout.records, chain.c.size() + 32);
  // Asked for none, or when the ring would be as long as the list, every record keeps its slot.
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, {0, chain.blocks}, false);
  EXPECT_EQ(layout.ring_size, 0u);
  EXPECT_EQ(layout.record, chain.c.lanes.j_slot);
  const Chain wide(12, {1, 2, 5});
  lay_out_j_side(layout, wide.c, wide.first_reader, wide.n, kBlock, {0, wide.blocks});
  EXPECT_EQ(layout.ring_size, 0u);
}

/// Plays the stepper's force pass through `layout`: run 0 goes down from its top block when
/// there are several runs, the others up, one block of each run in turn (as if concurrent);
/// a block's beads are updated once every kernel reading them is done, a run's waiting blocks
/// after all runs. Every read must find the record its candidate wrote.
void expect_records_survive(const Chain& chain, const std::vector<std::size_t>& split) {
  SCOPED_TRACE(::testing::Message() << "runs " << split.size() - 1 << ", first split " << split[1]);
  JSideLayout layout;
  lay_out_j_side(layout, chain.c, chain.first_reader, chain.n, kBlock, split);
  ASSERT_GT(layout.ring_size, 0u);
  const ContactCandidates& c = chain.c;
  std::vector<long> memory(layout.records, -1);
  const auto write_block = [&](std::size_t b) {
    for (Index t = c.first_of[b * kBlock]; t < c.first_of[std::min(chain.n, (b + 1) * kBlock)]; ++t)
      memory[std::size_t(layout.record[std::size_t(t)])] = t;
  };
  const auto read_block = [&](int run, std::size_t q) {
    const std::size_t base = layout.base_of(run, q);
    const Index mask = layout.mask_of(run, q);
    for (std::size_t k = q * kBlock; k < std::min(chain.n, (q + 1) * kBlock); ++k)
      for (Index e = c.as_j_start[k]; e < c.as_j_start[k + 1]; ++e)
        ASSERT_EQ(memory[base + std::size_t(e & mask)], c.as_j[std::size_t(e)])
            << "bead " << k << ", slot " << e;
  };
  const std::size_t runs = split.size() - 1;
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
        if (b >= layout.waiting_end[r]) read_block(int(r), b);
      }
      busy = true;
    }
  }
  for (std::size_t r = 1; r < runs; ++r)
    for (std::size_t q = split[r]; q < layout.waiting_end[r]; ++q) read_block(int(r), q);
}

TEST(JSideLayout, EveryRecordIsReadAsWrittenForAnySplit) {
  const Chain chain(80, {1, 2, 5, 7});
  expect_records_survive(chain, {0, chain.blocks});
  for (std::size_t s = 1; s < chain.blocks; s += 3)
    expect_records_survive(chain, {0, s, chain.blocks});
  expect_records_survive(chain, {0, 9, 13, chain.blocks});
  expect_records_survive(chain, {0, 20, 22, 30, chain.blocks});
}

}  // namespace
}  // namespace gs::dem
