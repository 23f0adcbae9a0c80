#pragma once
// Records with values that a lossy path would change, a bitwise comparison, and a scratch file:
// shared by the HDF5 record and results-file tests.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "protocols/ac_drive.hpp"
#include "protocols/preparation.hpp"
#include "protocols/quasistatic.hpp"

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

class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name)
      : dir_(std::filesystem::path(GS_BINARY_DIR) / "test_scratch" / ("records_" + name)) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path() const { return (dir_ / "records.h5").string(); }

 private:
  std::filesystem::path dir_;
};

inline StageReport stage_report() {
  StageReport r;
  r.stage = "relaxation";
  r.end = StageEnd::criterion;
  r.reason = "equilibrium at stage time 0.0086 s: stress error 1.5e-05 (tol 0.01)";
  r.simulated_time = 0.0086 + kDenorm;
  r.steps = 107500;
  r.wall_seconds = kThird;
  return r;
}

inline SampleRecord sample_record() {
  SampleRecord r;
  r.height = 9.903731424338733e-3;
  r.packing_fraction = 0.5944995133226741;
  r.coordination = 4.326;
  r.coordination_without_rattlers = 4.87598647125141;
  r.rattlers = 113;
  r.small_beads = 780;
  r.large_beads = 220;
  r.mass = 3.6798521949049553e-4;
  r.stress_bottom = kNegZero;
  r.stress_top = kNaN;
  r.kinetic_translational = kDenorm;
  r.kinetic_rotational = 5.853316240474767e-10;
  r.elastic_energy = 8.861961778019235e-06;
  return r;
}

inline CycleSeries cycle_series() {
  CycleSeries r;
  r.kind = "shear";
  r.lid_speed = 1e-7;
  r.leg_time = 0.2;
  r.reference_height = 1.2e-2 + kThird * 1e-9;
  r.inertial_number = 3.2e-9;
  r.wave_speed_estimate = kNaN;
  r.time = {0, 1e-3, 2e-3, kThird};
  r.strain = {kNegZero, 1e-8, kDenorm, -1e-8};
  r.stress = {1e5, 1e5 + kThird, kNaN, -1e300};
  r.report = stage_report();
  r.report.stage = "shear";
  r.report.end = StageEnd::completed;
  return r;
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

inline void expect_equal(const StageReport& a, const StageReport& b) {
  EXPECT_EQ(a.stage, b.stage);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_TRUE(same_bits(a.simulated_time, b.simulated_time));
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_TRUE(same_bits(a.wall_seconds, b.wall_seconds));
}

}  // namespace gs::protocols::testing
