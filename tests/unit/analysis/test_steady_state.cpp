// The steady-state test on synthetic signals with known answers: a driven sine plus a decaying
// transient settles once the transient has decayed below the tolerance, and not before.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/steady_state.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

struct Signal {
  std::vector<double> t, x;
};

/// 2e-3 + 1e-6 sin(omega t + 0.3) plus a transient e^{-t / tau} 5e-6 sin(1.7 omega t) and a slow
/// drift, sampled 40 times per period for `periods` periods.
Signal driven(double omega, double tau, int periods) {
  Signal s;
  const int spp = 40;
  const double dt = 2 * std::numbers::pi / omega / spp;
  for (int k = 0; k < periods * spp; ++k) {
    const double t = k * dt;
    s.t.push_back(t);
    s.x.push_back(2e-3 + 1e-6 * std::sin(omega * t + 0.3) +
                  5e-6 * std::exp(-t / tau) * std::sin(1.7 * omega * t) + 1e-9 * t * omega);
  }
  return s;
}

TEST(SteadyState, SettlesOnlyAfterTheTransientHasDecayed) {
  const double omega = 1e5, period = 2 * std::numbers::pi / omega;
  const double tau = 5 * period;
  const std::size_t window = 10 * 40;
  int first_settled = -1;
  for (int periods = 20; periods <= 100; ++periods) {
    const Signal s = driven(omega, tau, periods);
    const Settling r = settling(s.t, s.x, omega, window, 0.01);
    if (r.settled) {
      first_settled = periods;
      // Once settled, the fitted amplitude is the driven one, and the phase 0.3 rad.
      EXPECT_NEAR(std::abs(r.last), 1e-6, 2e-8);
      EXPECT_NEAR(std::arg(r.last), 0.3, 2e-2);
      break;
    }
  }
  // The transient's leak into the fundamental over a window falls as e^{-t/tau}; with a 5e-6
  // transient and a 1 % test on 1e-6 it must have fallen by ~1e-3: t ~ tau ln(500) ~ 31 periods
  // after the older window's start, i.e. settling between 35 and 60 periods.
  EXPECT_GE(first_settled, 30);
  EXPECT_LE(first_settled, 60);
}

TEST(SteadyState, APureSineSettlesAtOnceAndAGrowingOneNever) {
  const double omega = 2e5;
  Signal s = driven(omega, 1e-12, 20);  // no transient
  EXPECT_TRUE(settling(s.t, s.x, omega, 200, 1e-3).settled);
  // An amplitude ramping 2 % per period changes by 20 % between windows of 10 periods.
  for (std::size_t k = 0; k < s.x.size(); ++k)
    s.x[k] = 1e-6 * (1 + 0.02 * s.t[k] * omega / (2 * std::numbers::pi)) * std::sin(omega * s.t[k]);
  const Settling r = settling(s.t, s.x, omega, 400, 0.05);
  EXPECT_FALSE(r.settled);
  EXPECT_NEAR(r.change, 0.2 / 1.3, 0.02);
}

TEST(SteadyState, RefusesTooShortASeries) {
  const Signal s = driven(1e5, 1e-12, 3);
  EXPECT_THROW(settling(s.t, s.x, 1e5, 100, 0.01), InputError);
  EXPECT_THROW(settling(s.t, s.x, 1e5, 40, 0.0), InputError);
}

}  // namespace
}  // namespace gs::analysis
