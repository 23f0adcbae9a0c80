// The period-mean stress servo against its closed-form frequency response: a boxcar over one
// drive period in front of a proportional-integral law, so that the wall does not move at the
// drive frequency (its impedance is infinite there) and is a finite, known dashpot elsewhere.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "dem/walls/wall_motion.hpp"

namespace gs::dem {
namespace {

using Complex = std::complex<double>;

struct Response {
  Complex velocity_per_stress;  ///< wall velocity over stress, complex amplitude at Omega
  double largest_velocity = 0;
};

/// Feeds sigma_t + delta sin(Omega t) to a bottom period servo and fits the wall velocity's
/// oscillation at Omega after the start-up transient.
Response respond(const PeriodServoLaw& law, double omega_stress, double dt, int steps) {
  Wall w;
  w.normal_law = law;
  w.contacts = 1;
  const PeriodicBox box(1e-2, 1e-2);
  const double delta = 1e3;
  Complex sum = 0;
  double largest = 0;
  int fitted = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const double sigma = law.target_stress + delta * std::sin(omega_stress * t);
    w.force = Vec3(0, -sigma * box.area(), 0);  // bottom wall: compressive stress pushes down
    update_servo(w, 0, box, dt);
    if (k >= steps / 2) {
      // Projection on exp(-i Omega t) over whole periods of the stress gives 2 / (N i) x amp.
      sum += w.velocity_y * std::exp(Complex(0, -omega_stress * t));
      largest = std::max(largest, std::abs(w.velocity_y));
      ++fitted;
    }
  }
  // v = Im(V exp(i Omega t)) with V the complex amplitude: the projection gives V / (2 i).
  const Complex v = sum / double(fitted) * Complex(0, 2);
  return {v / delta, largest};
}

/// The law's response in closed form: with H the boxcar's transfer function over n samples,
/// e = -H delta, the rectangle-rule integral I = e dt / (1 - exp(-i Omega dt)),
/// v = C (gain_p e / T + gain_i I / T^2).
Complex closed_form(const PeriodServoLaw& law, double omega_stress, double dt) {
  const double n = law.period_steps, period = n * dt;
  const int whole = int(std::floor(n));
  Complex h = 0;
  for (int j = 0; j < whole; ++j) h += std::exp(Complex(0, -omega_stress * j * dt));
  h += (n - whole) * std::exp(Complex(0, -omega_stress * whole * dt));
  h /= n;
  const Complex integral = dt / (1.0 - std::exp(Complex(0, -omega_stress * dt)));
  return -law.compliance * h * (law.gain_p / period + law.gain_i * integral / (period * period));
}

PeriodServoLaw law(double window) {
  PeriodServoLaw s;
  s.target_stress = 1e5;
  s.compliance = 2e-11;  // l_y / M for 8 mm at 400 MPa
  s.gain_p = 1.0;
  s.gain_i = 0.2;
  s.max_speed = 6.0;
  s.restart_window(window, s.target_stress);
  return s;
}

TEST(PeriodServo, WallIsClampedAtTheDriveFrequency) {
  const double dt = 8e-8;
  const int window = 500;  // T = 4e-5 s, omega = 1.57e5 rad/s
  const double omega = 2 * std::numbers::pi / (window * dt);
  const Response at_drive = respond(law(window), omega, dt, 40 * window);
  const Response half = respond(law(window), 0.5 * omega, dt, 40 * window);
  // At omega the boxcar sees a constant mean: the wall does not oscillate, to rounding. (It may
  // drift at a constant speed, the open loop's memory of the start-up, which is not at omega.)
  EXPECT_LT(std::abs(at_drive.velocity_per_stress), 1e-9 * std::abs(half.velocity_per_stress))
      << "velocity per stress at the drive frequency " << std::abs(at_drive.velocity_per_stress);
  // And at the harmonics.
  const Response second = respond(law(window), 2 * omega, dt, 40 * window);
  EXPECT_LT(std::abs(second.velocity_per_stress), 1e-9 * std::abs(half.velocity_per_stress));
}

TEST(PeriodServo, AFractionalPeriodIsAveragedExactly) {
  // T / dt = 1570.8 steps, as for omega = 5e4 rad/s at dt = 8e-8 s: the oldest stored stress
  // counts 0.8, so that the mean spans one period and the drive stays (nearly) invisible.
  const double dt = 8e-8, steps = 1570.8;
  const double omega = 2 * std::numbers::pi / (steps * dt);
  const Response at_drive = respond(law(steps), omega, dt, 40 * 1571);
  const Response half = respond(law(steps), 0.5 * omega, dt, 40 * 1571);
  const Complex expected = closed_form(law(steps), omega, dt);
  // In closed form what remains is the sampled boxcar's O((omega dt)^2) departure from the
  // integral; the measured value is bounded by the projection's leakage of the open loop's
  // constant drift (20.0025 periods are projected).
  EXPECT_LT(std::abs(expected), 1e-6 * std::abs(half.velocity_per_stress));
  EXPECT_LT(std::abs(at_drive.velocity_per_stress), 5e-5 * std::abs(half.velocity_per_stress));
  // A whole-step window of 1571 leaks O(0.2 / 1571) of the response, ten times more.
  const Response rounded = respond(law(1571), omega, dt, 40 * 1571);
  EXPECT_GT(std::abs(rounded.velocity_per_stress), 10 * std::abs(at_drive.velocity_per_stress));
}

TEST(PeriodServo, ResponseAwayFromTheDriveMatchesTheClosedForm) {
  const double dt = 8e-8;
  const int window = 500;
  const double omega = 2 * std::numbers::pi / (window * dt);
  for (double ratio : {0.05, 0.3, 0.5, 1.37, 2.5}) {
    const double omega_stress = ratio * omega;
    // Whole periods of the stress in the fitted half, so that the projection is exact.
    const int per = int(std::llround(2 * std::numbers::pi / omega_stress / dt));
    const double exact_omega = 2 * std::numbers::pi / (per * dt);
    const int steps = 2 * per * std::max(1, int(std::ceil(20.0 * window / per)));
    const Response r = respond(law(window), exact_omega, dt, steps);
    const Complex expected = closed_form(law(window), exact_omega, dt);
    // The integral's start-up transient (a constant) decays only through the loop, which is
    // open here: it leaves a constant offset, which the projection over whole periods removes.
    EXPECT_NEAR(std::abs(r.velocity_per_stress), std::abs(expected), 1e-6 * std::abs(expected))
        << "Omega / omega = " << ratio;
    EXPECT_NEAR(std::arg(r.velocity_per_stress / expected), 0.0, 1e-6)
        << "Omega / omega = " << ratio;
    // The impedance the packing sees there: sigma / v = 1 / |v per stress| [Pa s / m].
    std::cout << "Omega / omega = " << ratio << ": impedance " << 1 / std::abs(expected)
              << " Pa s/m\n";
  }
}

TEST(PeriodServo, RestartKeepsTheMeanAcrossAFrequencyChange) {
  PeriodServoLaw s = law(400);
  Wall w;
  w.contacts = 1;
  const PeriodicBox box(1e-2, 1e-2);
  w.normal_law = s;
  for (int k = 0; k < 1000; ++k) {
    w.force = Vec3(0, -(0.9e5 + 10.0 * (k % 7)) * box.area(), 0);
    update_servo(w, 0, box, 8e-8);
  }
  PeriodServoLaw& running = std::get<PeriodServoLaw>(w.normal_law);
  const double mean = running.mean_stress();
  running.restart_window(377, mean);
  EXPECT_EQ(running.period_steps, 377);
  EXPECT_EQ(running.filled, 378);
  EXPECT_NEAR(running.mean_stress(), mean, 1e-9 * mean);
}

TEST(PeriodServo, TouchingNothingIsNoReasonToSlamIn) {
  // A wall that feels no stress moves in by its law: gain_p of the error's worth of travel
  // (C sigma_t) per period, not at v_max.
  PeriodServoLaw s = law(100);
  s.restart_window(100, 0.0);
  Wall w;
  w.normal_law = s;
  w.contacts = 0;
  update_servo(w, 1, PeriodicBox(1e-2, 1e-2), 8e-8);
  const double period = 100 * 8e-8;
  const double expected = s.compliance * (s.gain_p * s.target_stress / period +
                                          s.gain_i * s.target_stress * 8e-8 / (period * period));
  EXPECT_NEAR(w.velocity_y, -expected, 1e-12 * expected);  // the top wall moves down
  EXPECT_LT(std::abs(w.velocity_y), 6.0);
}

}  // namespace
}  // namespace gs::dem
