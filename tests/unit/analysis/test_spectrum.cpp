#include <gtest/gtest.h>

#include <limits>

#include "analysis/spectrum.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

std::vector<SweepPoint> three_points() {
  std::vector<SweepPoint> p(3);
  p[0] = {2e4, 2e-6, 0.1, 1e-6, 4.9, 0.01, 1e-9};
  p[1] = {1e4, 1e-6, 0.2, 1e-6, 4.8, 0.02, 2e-9};
  p[2] = {3e4, 6e-6, 0.3, 2e-6, 4.7, 0.03, 3e-9};
  return p;
}

TEST(Spectrum, SortsByFrequencyAndFormsTheTransferFunction) {
  const Spectrum s = build_spectrum(three_points());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.omega, (std::vector<double>{1e4, 2e4, 3e4}));
  EXPECT_EQ(s.local_strain, (std::vector<double>{1e-6, 2e-6, 6e-6}));
  EXPECT_EQ(s.phase, (std::vector<double>{0.2, 0.1, 0.3}));
  EXPECT_DOUBLE_EQ(s.transfer[0], 1.0);
  EXPECT_DOUBLE_EQ(s.transfer[1], 2.0);
  EXPECT_DOUBLE_EQ(s.transfer[2], 3.0);
  EXPECT_EQ(s.coordination, (std::vector<double>{4.8, 4.9, 4.7}));
  EXPECT_EQ(s.slipping_ratio, (std::vector<double>{0.02, 0.01, 0.03}));
  EXPECT_EQ(s.kinetic_energy, (std::vector<double>{2e-9, 1e-9, 3e-9}));
}

TEST(Spectrum, OptionalColumnsMayBeAbsentForAllPoints) {
  auto p = three_points();
  for (auto& q : p) q.kinetic_energy.reset();
  const Spectrum s = build_spectrum(p);
  EXPECT_TRUE(s.kinetic_energy.empty());
  EXPECT_EQ(s.coordination.size(), 3u);
}

TEST(Spectrum, RejectsBadInput) {
  EXPECT_THROW(build_spectrum({}), InputError);
  auto p = three_points();
  p[1].kinetic_energy.reset();  // present on some points only
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[2].omega = 1e4;  // duplicate frequency
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[0].local_strain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[0].coordination = std::numeric_limits<double>::infinity();
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[0].drive_strain = 0.0;
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[0].local_strain = -1e-6;
  EXPECT_THROW(build_spectrum(p), InputError);
  p = three_points();
  p[0].omega = -5.0;
  EXPECT_THROW(build_spectrum(p), InputError);
}

}  // namespace
}  // namespace gs::analysis
