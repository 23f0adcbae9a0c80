// HaloPlan: on a chain of beads cut into runs, every kernel reads each bead as the bead itself or
// its ghost, never another run's record; every candidate with a bead of another run is in that
// run's halo with the thin list's inputs and history; the records a run reads come from its own
// kernels and halo; and the i sides of a run's beads from a lower run's lane group are found.

#include "dem/halo_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "candidate_chain.hpp"
#include "dem/j_side_layout.hpp"

namespace gs::dem {
namespace {

using fixture::Chain;
using fixture::kBlock;

/// The chain with every per-candidate input and history set to values that tell the candidates
/// apart, so that a halo entry's copy can be traced to its slot.
Chain traced_chain(std::size_t beads, const std::vector<std::size_t>& reach) {
  Chain chain(beads, reach);
  CandidateLanes& l = chain.c.lanes;
  const std::size_t padded = l.padded_size();
  const auto fill = [&](auto& v, double scale) {
    v.resize(padded);
    for (std::size_t t = 0; t < padded; ++t) v[t] = decltype(v[0] + 0)(scale * double(t + 1));
  };
  fill(l.radius_sum, 1.0);
  fill(l.normal, 2.0);
  fill(l.damping, 3.0);
  fill(l.rolling_lever, 4.0);
  fill(l.xi_x, 5.0);
  fill(l.xi_y, 6.0);
  fill(l.xi_z, 7.0);
  l.image_x.resize(padded);
  l.image_z.resize(padded);
  l.pair_code.resize(padded);
  l.status.resize(padded);
  for (std::size_t t = 0; t < padded; ++t) {
    l.image_x[t] = std::int8_t(int(t % 3) - 1);
    l.image_z[t] = std::int8_t(int((t / 3) % 3) - 1);
    l.pair_code[t] = std::uint8_t(t % 7);
    l.status[t] = ContactStatus(t % 3);
  }
  return chain;
}

void expect_halo_plan(const Chain& chain, const std::vector<std::size_t>& split) {
  SCOPED_TRACE(::testing::PrintToString(split));
  const ContactCandidates& c = chain.c;
  const CandidateLanes& l = c.lanes;
  const std::size_t n = chain.n, m = c.size(), runs = split.size() - 1;
  JSideLayout j;
  lay_out_j_side(j, c, chain.first_reader, n, kBlock, split);
  HaloPlan h;
  const std::size_t i_records = l.padded_size() + 24;  // an i-side layout's, with a ring
  plan_halo(h, c, chain.groups, j, i_records, n, kBlock);
  ASSERT_EQ(h.runs.size(), runs);
  const auto run_of = [&](Index k) { return std::size_t(j.run_of[std::size_t(k) / kBlock]); };
  const auto scratch_of = [&](Index record) -> long {
    if (std::size_t(record) < h.scratch_first) return -1;
    return long((std::size_t(record) - h.scratch_first) / HaloPlan::kScratchRecords);
  };
  EXPECT_EQ(h.scratch_first, j.records);
  EXPECT_EQ(h.records, j.records + runs * HaloPlan::kScratchRecords);

  // Ghost records: run r's exported beads, in bead order, at n + ghost_first + q.
  std::vector<Index> bead_of_ghost(h.ghosts, -1);
  std::size_t ghosts = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const RunHalo& run = h.runs[r];
    EXPECT_EQ(run.ghost_first, ghosts);
    EXPECT_TRUE(std::is_sorted(run.exported.begin(), run.exported.end()));
    for (std::size_t q = 0; q < run.exported.size(); ++q) {
      EXPECT_EQ(run_of(run.exported[q]), r);
      bead_of_ghost[run.ghost_first + q] = run.exported[q];
    }
    ghosts += run.exported.size();
  }
  EXPECT_EQ(ghosts, h.ghosts);
  // What a run reads as bead k: k itself if it is the run's, else k's ghost.
  const auto expect_reads = [&](std::size_t r, Index read, Index bead, const RunHalo& reader) {
    if (run_of(bead) == r) {
      EXPECT_EQ(read, bead);
      return;
    }
    ASSERT_GE(std::size_t(read), n);
    ASSERT_LT(std::size_t(read) - n, h.ghosts);
    EXPECT_EQ(bead_of_ghost[std::size_t(read) - n], bead);
    const auto& from = reader.reads_from;
    EXPECT_NE(std::find(from.begin(), from.end(), int(run_of(bead))), from.end());
  };

  // The kernels, and which halos must hold each candidate.
  std::vector<std::vector<std::size_t>> expected(runs);
  for (std::size_t b = 0; b < chain.blocks; ++b) {
    const std::size_t r = std::size_t(j.run_of[b]);
    for (std::size_t t = chain.groups[b]; t < std::min(chain.groups[b + 1], m); ++t) {
      expect_reads(r, h.kernel_i[t], l.i[t], h.runs[r]);
      expect_reads(r, h.kernel_j[t], l.j[t], h.runs[r]);
      if (run_of(l.i[t]) != r || run_of(l.j[t]) != r) {
        EXPECT_GE(b, h.runs[r].first_ghost_reader);
      }
      if (run_of(l.j[t]) == r) {
        EXPECT_EQ(h.kernel_j_record[t], j.record[t]);
      } else {
        EXPECT_EQ(scratch_of(h.kernel_j_record[t]), long(r));
        expected[run_of(l.j[t])].push_back(t);
      }
      if (run_of(l.i[t]) != r && run_of(l.i[t]) != run_of(l.j[t]))
        expected[run_of(l.i[t])].push_back(t);
    }
  }

  std::size_t twice = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const RunHalo& run = h.runs[r];
    std::sort(expected[r].begin(), expected[r].end());
    EXPECT_EQ(run.slot, std::vector<Index>(expected[r].begin(), expected[r].end()));
    twice += run.slot.size();
    const CandidateLanes& e = run.lanes;
    ASSERT_EQ(e.padded_size() % CandidateLanes::kLanes, 0u);
    ASSERT_GE(e.padded_size(), run.slot.size());
    for (std::size_t q = 0; q < run.slot.size(); ++q) {
      const std::size_t t = std::size_t(run.slot[q]);
      expect_reads(r, e.i[q], l.i[t], run);
      expect_reads(r, e.j[q], l.j[t], run);
      if (run_of(l.j[t]) == r)
        EXPECT_EQ(e.j_slot[q], j.record[t]);
      else
        EXPECT_EQ(scratch_of(e.j_slot[q]), long(r));
      EXPECT_EQ(e.image_x[q], l.image_x[t]);
      EXPECT_EQ(e.image_z[q], l.image_z[t]);
      EXPECT_EQ(e.radius_sum[q], l.radius_sum[t]);
      EXPECT_EQ(e.normal[q], l.normal[t]);
      EXPECT_EQ(e.damping[q], l.damping[t]);
      EXPECT_EQ(e.rolling_lever[q], l.rolling_lever[t]);
      EXPECT_EQ(e.pair_code[q], l.pair_code[t]);
      EXPECT_EQ(e.xi_x[q], l.xi_x[t]);
      EXPECT_EQ(e.xi_y[q], l.xi_y[t]);
      EXPECT_EQ(e.xi_z[q], l.xi_z[t]);
      EXPECT_EQ(e.status[q], l.status[t]);
    }
    // The padding is inert on a bead of the run and writes only the run's scratch.
    for (std::size_t q = run.slot.size(); q < e.padded_size(); ++q) {
      EXPECT_EQ(e.i[q], e.j[q]);
      EXPECT_EQ(run_of(e.i[q]), r);
      EXPECT_EQ(e.radius_sum[q], 0.0);
      EXPECT_EQ(scratch_of(e.j_slot[q]), long(r));
    }
    // The i sides of the run's beads computed by other runs' kernels.
    for (std::size_t b = split[r]; b < split[r + 1]; ++b)
      for (std::size_t k = b * kBlock; k < std::min(n, (b + 1) * kBlock); ++k)
        for (Index s = c.first_of[k]; s < c.first_of[k + 1]; ++s) {
          if (std::size_t(s) >= chain.groups[split[r]]) continue;  // the run's own kernels
          const std::size_t entry = std::size_t(run.straddle_entry + (s - run.straddle_slot));
          ASSERT_LT(entry, run.slot.size());
          EXPECT_EQ(run.slot[entry], s);
        }
  }
  EXPECT_EQ(h.evaluated_twice, twice);
  // Each halo's i-side results past the layout's records, apart from the others'.
  std::size_t i_end = i_records;
  for (const RunHalo& run : h.runs) {
    EXPECT_GE(run.i_side_first, i_end);
    i_end = run.i_side_first + run.lanes.padded_size();
  }
  EXPECT_LE(i_end, h.i_records);
  if (runs == 1) {
    EXPECT_EQ(h.ghosts, 0u);
    EXPECT_EQ(twice, 0u);
  }
}

TEST(HaloPlan, EveryRunReadsOnlyItsOwnBeadsAndGhostsForAnySplit) {
  const Chain chain = traced_chain(80, {1, 2, 5, 7});
  expect_halo_plan(chain, {0, chain.blocks});
  for (std::size_t s = 1; s < chain.blocks; ++s) expect_halo_plan(chain, {0, s, chain.blocks});
  expect_halo_plan(chain, {0, 9, 13, chain.blocks});
  expect_halo_plan(chain, {0, 20, 22, 30, chain.blocks});
  // Runs of one block, thinner than a kernel's reach: candidates across three runs.
  expect_halo_plan(chain, {0, 18, 19, 20, 21, chain.blocks});
}

TEST(HaloPlan, ALaneGroupStraddlingARunBoundaryIsInTheUpperRunsHalo) {
  // Three candidates a bead: lane groups of eight straddle most block boundaries.
  const Chain chain = traced_chain(60, {1, 3, 4});
  std::size_t straddling = 0;
  for (std::size_t s = 1; s < chain.blocks; ++s) {
    expect_halo_plan(chain, {0, s, chain.blocks});
    if (std::size_t(chain.c.first_of[s * kBlock]) < chain.groups[s]) ++straddling;
  }
  EXPECT_GT(straddling, 0u) << "the chain must have lane groups across block boundaries";
}

// A plan kept while passes went on without it takes the thin list's histories again, every entry
// its own slot's, and keeps everything else it had.
TEST(HaloPlan, ARefreshTakesEveryEntrysHistoryFromItsSlot) {
  Chain chain = traced_chain(80, {1, 2, 5, 7});
  JSideLayout j;
  lay_out_j_side(j, chain.c, chain.first_reader, chain.n, kBlock, {0, 9, 13, chain.blocks});
  HaloPlan h;
  plan_halo(h, chain.c, chain.groups, j, chain.c.lanes.padded_size(), chain.n, kBlock);
  const HaloPlan planned = h;
  CandidateLanes& l = chain.c.lanes;
  for (std::size_t t = 0; t < l.xi_x.size(); ++t) {
    l.xi_x[t] = -0.5 * double(t + 1);
    l.xi_y[t] = -0.25 * double(t + 1);
    l.xi_z[t] = -0.125 * double(t + 1);
    l.status[t] = ContactStatus((t + 1) % 3);
  }
  refresh_halo_history(h, l);
  std::size_t entries = 0;
  for (std::size_t r = 0; r < h.runs.size(); ++r) {
    const CandidateLanes &got = h.runs[r].lanes, &before = planned.runs[r].lanes;
    for (std::size_t q = 0; q < h.runs[r].slot.size(); ++q, ++entries) {
      const std::size_t t = std::size_t(h.runs[r].slot[q]);
      EXPECT_EQ(got.xi_x[q], l.xi_x[t]);
      EXPECT_EQ(got.xi_y[q], l.xi_y[t]);
      EXPECT_EQ(got.xi_z[q], l.xi_z[t]);
      EXPECT_EQ(got.status[q], l.status[t]);
      EXPECT_EQ(got.i[q], before.i[q]);
      EXPECT_EQ(got.j[q], before.j[q]);
      EXPECT_EQ(got.j_slot[q], before.j_slot[q]);
      EXPECT_EQ(got.normal[q], before.normal[q]);
    }
  }
  EXPECT_GT(entries, 0u);
  EXPECT_EQ(h.kernel_i, planned.kernel_i);
  EXPECT_EQ(h.kernel_j_record, planned.kernel_j_record);
}

}  // namespace
}  // namespace gs::dem
