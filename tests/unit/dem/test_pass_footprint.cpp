// pass_footprint (src/dem/observe/pass_footprint): the bytes a force pass reads or writes, from
// the sizes of the records a bead and a candidate have, and how the terms and tables that are on
// change them.

#include "dem/observe/pass_footprint.hpp"

#include <gtest/gtest.h>

#include "dem/stepper.hpp"
#include "packing_fixture.hpp"

namespace gs::dem {
namespace {

using testing::overlapping_packing;

TEST(PassFootprint, CountsTheRecordsOfBeadsAndCandidates) {
  DemState s = overlapping_packing();
  Stepper stepper(s, 1);
  stepper.run(5);
  const std::size_t n = s.particles.size(), padded = stepper.candidates().lanes.padded_size();
  ASSERT_GT(padded, 0u);
  ASSERT_TRUE(stepper.candidates().lanes.coded) << "two radii of one material: a pair table";
  const PassFootprint f = pass_footprint(stepper);
  // A bead: its 96-byte pass record and two 4-byte candidate offsets (its float position at the
  // candidates' build is read only on the steps that measure the displacements).
  EXPECT_EQ(f.beads, n * (96 + 8));
  // A candidate with friction and a pair code: i, j and its j-side record (4 bytes each), two
  // image bytes, the code, three doubles of history and a status byte.
  EXPECT_EQ(f.candidates, padded * (12 + 2 + 1 + 24 + 1));
  EXPECT_GT(f.results, 0u);
  EXPECT_EQ(f.total(), f.beads + f.candidates + f.results);

  // Constants per candidate instead of the table: four doubles instead of a byte.
  stepper.set_pair_tables(false);
  EXPECT_EQ(pass_footprint(stepper).candidates, f.candidates + padded * (32 - 1));
}

TEST(PassFootprint, AFrictionlessPassStreamsNoHistory) {
  DemState s = overlapping_packing();
  s.material.friction = 0;
  Stepper stepper(s, 1);
  stepper.run(5);
  const std::size_t padded = stepper.candidates().lanes.padded_size();
  EXPECT_EQ(pass_footprint(stepper).candidates, padded * (12 + 2 + 1 + 1));
}

}  // namespace
}  // namespace gs::dem
