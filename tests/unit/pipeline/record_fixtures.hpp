#pragma once
// An AC step record with values that a lossy path would change, and a bitwise comparison.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "protocols/ac_drive.hpp"

namespace gs::protocols::testing {

/// Values whose bits a lossy path would change: -0, a NaN with a payload, the smallest
/// denormal, a non-terminating binary fraction, and extremes.
inline const double kNegZero = -0.0;
inline const double kNaN = std::bit_cast<double>(std::uint64_t(0x7ff800000000abcdULL));
inline const double kDenorm = std::numeric_limits<double>::denorm_min();
inline const double kThird = 1.0 / 3.0;

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

inline AcStepRecord ac_step_record(std::size_t samples = 5, std::size_t slabs = 3) {
  AcStepRecord r;
  r.omega = 1.26e5;
  r.amplitude = 1e-7;
  r.drive_strain = 1e-7 / 9.9e-3;
  r.start_time = 0.05 + kDenorm;
  r.mean_height = 9.9e-3;
  r.periods = 30;
  r.averaging_periods = 20;
  r.samples_per_period = 50;
  r.layer_beads = 211;
  r.layer_mass = kThird * 1e-4;
  r.sample_mass = 3.68e-4;
  r.wall_seconds = 12.5;
  std::vector<std::vector<Real>*> series = {
      &r.time,          &r.layer_height, &r.coordination, &r.slipping_ratio, &r.layer_kinetic,
      &r.total_kinetic, &r.bottom_y,     &r.top_y,        &r.bottom_stress,  &r.top_stress};
  for (std::size_t k = 0; k < series.size(); ++k)
    for (std::size_t i = 0; i < samples; ++i)
      series[k]->push_back(i == 1 ? kNaN : i == 2 ? kNegZero : double(k + 1) * kThird * double(i));
  r.slab_y.resize(slabs);
  for (std::size_t s = 0; s < slabs; ++s)
    for (std::size_t i = 0; i < samples; ++i)
      r.slab_y[s].push_back(i == 0 ? kDenorm : 1e-3 * double(s) + kThird * 1e-9 * double(i));
  return r;
}

}  // namespace gs::protocols::testing
