// MeasuredChoice: both ways settled first, then alternated stretches of passes with and without
// the way, the faster kept for kHold passes (holding), then measured again; a disturbed pass
// does not decide; compared, it measures throughout and keeps the medians.

#include "dem/measured_choice.hpp"

#include <gtest/gtest.h>

namespace gs::dem {
namespace {

/// Runs one measurement of `choice` with passes taking `with` and `without` seconds (one pass
/// of each way `spike` times longer); returns how many passes took the way.
int measure(MeasuredChoice& choice, double with, double without, double spike = 1) {
  int with_way = 0, passes = MeasuredChoice::kStretch * MeasuredChoice::kStretches;
  for (int p = 0; p < passes; ++p) {
    const bool h = choice.next();
    with_way += h;
    const bool spiked = p == 3 || p == MeasuredChoice::kStretch + 3;
    choice.record((h ? with : without) * (spiked ? spike : 1));
  }
  return with_way;
}

TEST(MeasuredChoice, KeepsTheFasterWayAndMeasuresAgain) {
  MeasuredChoice choice;
  // The first passes take the way, then as many do not, unmeasured: both ways settle.
  for (std::int64_t p = 0; p < 2 * MeasuredChoice::kSettle; ++p) {
    EXPECT_FALSE(choice.holding()) << p;
    EXPECT_EQ(choice.next(), p < MeasuredChoice::kSettle) << p;
    choice.record(p < MeasuredChoice::kSettle ? 9.0 : 0.1);
  }
  EXPECT_EQ(choice.measurements(), 0);
  EXPECT_EQ(measure(choice, 1.0, 2.0), MeasuredChoice::kStretch * MeasuredChoice::kStretches / 2);
  EXPECT_EQ(choice.measurements(), 1);
  EXPECT_TRUE(choice.chosen());
  for (std::int64_t p = 0; p + 1 < MeasuredChoice::kHold; ++p) {
    EXPECT_TRUE(choice.holding()) << p;
    EXPECT_TRUE(choice.next());
    choice.record(5.0);  // the held way's times are not measurements
  }
  EXPECT_TRUE(choice.next());
  choice.record(5.0);
  EXPECT_FALSE(choice.holding());
  // Measuring again: now the way is the slower, even with a 100x slower pass of the other.
  measure(choice, 2.0, 1.0, 100.0);
  EXPECT_EQ(choice.measurements(), 2);
  EXPECT_FALSE(choice.chosen());
  EXPECT_FALSE(choice.next());
}

TEST(MeasuredChoice, ComparedKeepsMeasuringAndKeepsEveryPassTime) {
  MeasuredChoice choice(true);
  measure(choice, 3.0, 4.0);
  measure(choice, 1.0, 2.0, 1000.0);
  measure(choice, 1.0, 2.0);
  EXPECT_EQ(choice.measurements(), 3);
  EXPECT_EQ(choice.median_with(), 1.0);
  EXPECT_EQ(choice.median_without(), 2.0);
  // No hold: the next pass starts the next measurement with the way.
  EXPECT_FALSE(choice.holding());
  EXPECT_TRUE(choice.next());
}

}  // namespace
}  // namespace gs::dem
