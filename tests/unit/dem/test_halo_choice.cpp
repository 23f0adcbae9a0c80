// HaloChoice: both ways settled first, then alternated stretches of passes with and without the
// halo, the faster way kept for kHold passes, then measured again; a disturbed pass does not
// decide; compared, it measures throughout and keeps the medians.

#include "dem/halo_choice.hpp"

#include <gtest/gtest.h>

namespace gs::dem {
namespace {

/// Runs one measurement of `choice` with passes taking `with` and `without` seconds (one pass
/// of each way `spike` times longer); returns how many passes used the halo.
int measure(HaloChoice& choice, double with, double without, double spike = 1) {
  int halo = 0, passes = HaloChoice::kStretch * HaloChoice::kStretches;
  for (int p = 0; p < passes; ++p) {
    const bool h = choice.next();
    halo += h;
    const bool spiked = p == 3 || p == HaloChoice::kStretch + 3;
    choice.record((h ? with : without) * (spiked ? spike : 1));
  }
  return halo;
}

TEST(HaloChoice, KeepsTheFasterWayAndMeasuresAgain) {
  HaloChoice choice;
  // The first passes use the halo, then as many do not, unmeasured: both ways settle.
  for (std::int64_t p = 0; p < 2 * HaloChoice::kSettle; ++p) {
    EXPECT_EQ(choice.next(), p < HaloChoice::kSettle) << p;
    choice.record(p < HaloChoice::kSettle ? 9.0 : 0.1);
  }
  EXPECT_EQ(choice.measurements(), 0);
  EXPECT_EQ(measure(choice, 1.0, 2.0), HaloChoice::kStretch * HaloChoice::kStretches / 2);
  EXPECT_EQ(choice.measurements(), 1);
  EXPECT_TRUE(choice.chosen());
  for (std::int64_t p = 0; p + 1 < HaloChoice::kHold; ++p) {
    EXPECT_TRUE(choice.next());
    choice.record(5.0);  // the held way's times are not measurements
  }
  EXPECT_TRUE(choice.next());
  choice.record(5.0);
  // Measuring again: now the halo is the slower way, even with a 100x slower pass of the other.
  measure(choice, 2.0, 1.0, 100.0);
  EXPECT_EQ(choice.measurements(), 2);
  EXPECT_FALSE(choice.chosen());
  EXPECT_FALSE(choice.next());
}

TEST(HaloChoice, ComparedKeepsMeasuringAndKeepsEveryPassTime) {
  HaloChoice choice(true);
  measure(choice, 3.0, 4.0);
  measure(choice, 1.0, 2.0, 1000.0);
  measure(choice, 1.0, 2.0);
  EXPECT_EQ(choice.measurements(), 3);
  EXPECT_EQ(choice.median_with(), 1.0);
  EXPECT_EQ(choice.median_without(), 2.0);
  // No hold: the next pass starts the next measurement with the halo.
  EXPECT_TRUE(choice.next());
}

}  // namespace
}  // namespace gs::dem
