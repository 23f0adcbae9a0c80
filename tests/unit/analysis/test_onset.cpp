// The onset of a resonance: the first upward crossing of a fraction of the top, from the lowest
// point below it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "analysis/onset.hpp"

namespace gs::analysis {
namespace {

std::vector<double> grid(double from, double step, int count) {
  std::vector<double> w;
  for (int k = 0; k < count; ++k) w.push_back(from + step * k);
  return w;
}

TEST(Onset, IsTheLinearCrossingOfTheFractionOfTheTop) {
  const std::vector<double> w = grid(0, 1, 11);
  std::vector<double> y;
  for (double x : w) y.push_back(2 * x);                      // top 20 at w = 10
  EXPECT_DOUBLE_EQ(resonance_onset(w, y, 0, 10, 0.75), 7.5);  // 15 reached half-way 7..8
  EXPECT_DOUBLE_EQ(resonance_onset(w, y, 0, 10, 0.8), 8.0);   // exactly on a grid point
  EXPECT_DOUBLE_EQ(resonance_onset(w, y, 0, 10, 1.0), 10.0);
}

TEST(Onset, StartsFromTheLowestPointBelowTheTop) {
  // The tail of a lower mode (high at the start), a trough, then the rise to the top at 1.0.
  const std::vector<double> w = grid(0, 1, 9);
  const std::vector<double> y = {0.95, 0.7, 0.3, 0.2, 0.4, 0.6, 0.9, 1.0, 0.8};
  EXPECT_DOUBLE_EQ(resonance_onset(w, y, 0, 7), 5.0 + (0.8 - 0.6) / (0.9 - 0.6));
  // Where even the lowest point is above the level, the onset is that point.
  EXPECT_DOUBLE_EQ(resonance_onset(w, y, 0, 7, 0.1), 3.0);
}

TEST(Onset, StaysPutWhereTheHighestPointOfANoisyPlateauJumps) {
  // A steep rise at 1e5 rad/s into a flat plateau with a ripple of 7 % at scales below the grid
  // step, sampled on a grid by 190 rad/s and on the same grid moved by half a step: on each
  // grid the ripple looks like noise, so the highest point lands on another maximum of the
  // plateau, while the onset moves by less than a grid step.
  const auto response = [](double x) {
    const double rise = 1.0 / (1.0 + std::exp(-(x - 1e5) / 400.0));
    const double ripple = 1.0 + 0.04 * std::sin(x / 37.3) + 0.03 * std::sin(x / 91.7);
    return rise * ripple;
  };
  double onsets[2], tops[2];
  for (int shifted = 0; shifted < 2; ++shifted) {
    const std::vector<double> w = grid(9e4 + 95.0 * shifted, 190, 150);
    std::vector<double> y;
    for (double x : w) y.push_back(response(x));
    const std::size_t top = std::size_t(std::max_element(y.begin(), y.end()) - y.begin());
    tops[shifted] = w[top];
    onsets[shifted] = resonance_onset(w, y, 0, top);
  }
  EXPECT_GT(std::abs(tops[1] - tops[0]), 1000.0) << tops[0] << " " << tops[1];
  EXPECT_LT(std::abs(onsets[1] - onsets[0]), 190.0) << onsets[0] << " " << onsets[1];
  EXPECT_NEAR(onsets[0], 1e5, 1e3);
}

TEST(Onset, RefusesARangeThatDoesNotEndAtItsTop) {
  const std::vector<double> w = grid(0, 1, 3), y = {0, 1, 2};
  EXPECT_THROW(resonance_onset(w, y, 2, 1), std::logic_error);
  EXPECT_THROW(resonance_onset(w, y, 0, 3), std::logic_error);
}

}  // namespace
}  // namespace gs::analysis
