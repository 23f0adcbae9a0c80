// Numerical-stability stress suite (docs/stability.md): each extreme either completes with sane
// diagnostics (energy balance, overlap maxima, wall stress, all finite) or stops with a diagnosed
// NumericalError naming step, bead and quantity; none may produce NaN output or hang.
//
// StabilityQuick.* runs in the default suite (label validation); StabilityHeavy.* is the full
// suite (label stability, configured with -DGRAINSWEEP_STABILITY_SUITE=ON). Every case prints a
// "[stability]" line with the figures docs/stability.md quotes.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "../unit/protocols/sample_fixture.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/integrate/time_step_rule.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "io/scene_json.hpp"
#include "protocols/ac_drive.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"

namespace gs::validation {
namespace {

using dem::DemState;

void report(const std::string& scenario, const std::string& outcome, const std::string& figure) {
  std::printf("[stability] %s | %s | %s\n", scenario.c_str(), outcome.c_str(), figure.c_str());
  std::fflush(stdout);
}

/// The largest overlap of any contact (bead-bead or bead-wall) over the smaller radius.
Real max_relative_overlap(const DemState& s) {
  const dem::Particles& p = s.particles;
  Real worst = 0;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const auto i = s.pairs.i[k], j = s.pairs.j[k];
    const Real d =
        p.radius[i] + p.radius[j] - s.box.minimum_image(p.position[i] - p.position[j]).norm();
    worst = std::max(worst, d / std::min(p.radius[i], p.radius[j]));
  }
  for (std::size_t k = 0; k < p.size(); ++k) {
    worst = std::max(worst, (p.radius[k] - (p.position[k].y() - s.walls[0].y)) / p.radius[k]);
    worst = std::max(worst, (p.radius[k] - (s.walls[1].y - p.position[k].y())) / p.radius[k]);
  }
  return worst;
}

bool all_finite(const DemState& s) {
  const dem::Particles& p = s.particles;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!p.position[k].allFinite() || !p.velocity[k].allFinite() ||
        !p.angular_velocity[k].allFinite() || !p.force[k].allFinite())
      return false;
  return std::isfinite(s.walls[0].y) && std::isfinite(s.walls[1].y) &&
         s.walls[0].force.allFinite() && s.walls[1].force.allFinite();
}

bool all_finite(const std::vector<Real>& v) {
  return std::all_of(v.begin(), v.end(), [](Real x) { return std::isfinite(x); });
}

DemState packed_benchmark() {
  return io::load_scene(std::string(GS_SOURCE_DIR) + "/data/bench/packed_4100.json").state;
}

/// A stopped run's message must name the step, a bead and a quantity.
void expect_diagnosed(const std::string& message) {
  EXPECT_NE(message.find("step "), std::string::npos) << message;
  EXPECT_NE(message.find("bead "), std::string::npos) << message;
  EXPECT_TRUE(message.find("overlap") != std::string::npos ||
              message.find("displacement") != std::string::npos ||
              message.find("not finite") != std::string::npos ||
              message.find("wall at y") != std::string::npos)
      << message;
}

dem::TimeStepRule rule_for(const DemState& s) {
  const auto& r = s.particles.radius;
  return dem::time_step_rule(s.material, *std::min_element(r.begin(), r.end()),
                             s.settings.overlap_limit);
}

// ---- dt sweep on the packed benchmark state (4100 beads at 700 kPa, walls fixed) -------------

struct DtOutcome {
  Real dt = 0;
  bool stopped = false;
  std::string message;
  Real energy_ratio = 0;  ///< E_end / E_start (damping on: must not grow when stable)
  Real max_overlap = 0;
};

DtOutcome run_at_dt(const DemState& packed, Real dt, std::int64_t steps) {
  DemState s = packed;
  s.settings.dt = dt;
  dem::Stepper stepper(s, 2);
  stepper.evaluate_forces();  // builds the contact list the elastic energy is summed over
  const Real e0 = dem::energy(s).total();
  DtOutcome o;
  o.dt = dt;
  try {
    stepper.run(steps);
  } catch (const NumericalError& e) {
    o.stopped = true;
    o.message = e.what();
  }
  o.energy_ratio = dem::energy(s).total() / e0;
  o.max_overlap = max_relative_overlap(s);
  return o;
}

/// Steps the packed state at dt = factor x 8e-8 s, from the paper's step up to the first that
/// stops. At the paper's step the loaded state (its tangential histories are not in the scene
/// file) settles and loses a few per cent of its energy through the contact damping; a step is
/// "accurate" while it loses about as much, "degraded" when it loses clearly more (integration
/// errors heat the packing, which the damping drains: the stress state is lost), and a blow-up
/// must stop with a diagnosed error.
void dt_sweep(std::int64_t steps, const std::vector<Real>& factors) {
  const DemState packed = packed_benchmark();
  const dem::TimeStepRule rule = rule_for(packed);
  std::printf(
      "[stability] rule: k_n = %.4g N/m, k_t = %.4g N/m, m_min = %.4g kg, dt_c = %.4g s, "
      "safe %.4g s, refused above %.4g s\n",
      rule.normal_stiffness, rule.tangential_stiffness, rule.smallest_mass, rule.critical,
      rule.safe(), rule.refused());
  Real reference = 0, last_accurate = 0, first_degraded = 0, blowup = 0;
  for (const Real f : factors) {
    const DtOutcome o = run_at_dt(packed, f * 8e-8, steps);
    if (reference == 0) reference = o.energy_ratio;
    const bool accurate = !o.stopped && std::abs(o.energy_ratio - reference) < 0.02;
    std::printf(
        "[stability] dt = %.3g s (%.2f dt_c): %s, E_end/E_start = %.4f, max overlap %.3g r%s%s\n",
        o.dt, o.dt / rule.critical,
        o.stopped  ? "stopped"
        : accurate ? "accurate"
                   : "degraded",
        o.energy_ratio, o.max_overlap, o.stopped ? ": " : "", o.message.c_str());
    if (o.stopped) {
      expect_diagnosed(o.message);
      blowup = o.dt;
      break;
    }
    // Energy may leave through the damping; it must never appear undiagnosed.
    EXPECT_LT(o.energy_ratio, 1.0) << "dt = " << o.dt;
    if (accurate) last_accurate = o.dt;
    if (!accurate && first_degraded == 0) first_degraded = o.dt;
  }
  ASSERT_GT(blowup, 0) << "no time step of the sweep blew up";
  // The paper's step is within the safe range, the safe step is accurate on this state, and the
  // refusal starts above every step that was accurate.
  EXPECT_LE(8e-8, rule.safe());
  EXPECT_LE(rule.safe(), last_accurate);
  EXPECT_GT(rule.refused(), last_accurate);
  report("dt swept from 8e-8 s on the packed 4100-bead state (700 kPa)",
         blowup > rule.refused() ? "accurate up to the rule, blow-up diagnosed above the refusal"
                                 : "accurate up to the rule, blow-up diagnosed",
         msg("accurate up to ", last_accurate / rule.critical, " dt_c, degraded from ",
             first_degraded / rule.critical, " dt_c, blow-up at ", blowup / rule.critical,
             " dt_c (", blowup, " s), diagnosed; dt_c = ", rule.critical, " s"));
}

TEST(StabilityQuick, TimeStepSweepOnThePackedState) {
  dt_sweep(150, {1, 1.3, 12});
}

TEST(StabilityHeavy, TimeStepSweepOnThePackedState) {
  dt_sweep(3000, {1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 8, 10, 12, 16});
}

// ---- energy drift with every dissipation off ---------------------------------------------------

/// 12 beads at up to 0.5 m/s in a 2.4 mm periodic box between fixed walls, e = 1, mu_s = mu_r = 0,
/// no air damping: the only energy is kinetic and Hertz elastic, and nothing dissipates. A small
/// scene, so that 1e7 steps (1.2e8 bead-steps, thousands of collisions) take seconds.
DemState conservative_gas() {
  DemState s;
  s.material.friction = 0;
  s.material.rolling_friction = 0;
  s.material.restitution = 1;
  s.material.air_damping = 0;
  s.box = dem::PeriodicBox(2.4e-3, 2.4e-3);
  s.walls[0].y = 0;
  s.walls[1].y = 2.4e-3;
  dem::RandomPackingSpec spec;
  spec.count = 12;
  spec.seed = 5;
  spec.y_low = 0;
  spec.y_high = 2.4e-3;
  dem::insert_random_packing(s, spec);
  const CounterRng rng(9, 1);
  std::uint64_t draw = 0;
  for (Vec3& v : s.particles.velocity)
    for (int c = 0; c < 3; ++c) v[c] = rng.uniform(draw++) - 0.5;  // [m/s]
  return s;
}

void energy_drift(std::int64_t steps) {
  DemState s = conservative_gas();
  dem::Stepper stepper(s, 1);
  stepper.evaluate_forces();
  const Real e0 = dem::energy(s).total();
  Real worst = 0;
  const std::int64_t chunk = steps / 100;
  for (std::int64_t done = 0; done < steps; done += chunk) {
    ASSERT_NO_THROW(stepper.run(chunk));
    worst = std::max(worst, std::abs(dem::energy(s).total() - e0) / e0);
  }
  const Real drift = (dem::energy(s).total() - e0) / e0;
  ASSERT_TRUE(all_finite(s));
  // Velocity Verlet conserves energy up to O(dt^2) errors inside each Hertz contact, which
  // cancel over a collision up to the contact onset's rounding: no systematic drift.
  EXPECT_LT(worst, 5e-3);
  report(msg("energy drift, all dissipation off, ", steps, " steps (12 beads)"),
         "completes; energy conserved", msg("|E - E0|/E0 <= ", worst, " (end ", drift, ")"));
}

TEST(StabilityQuick, EnergyDriftWithoutDissipation) {
  energy_drift(200'000);
}

TEST(StabilityHeavy, EnergyDriftWithoutDissipation) {
  energy_drift(10'000'000);
}

// ---- AC-drive extremes on small prepared samples ----------------------------------------------

struct DriveOutcome {
  std::optional<std::string> error;
  protocols::AcStepRecord record;
  Real max_overlap = 0;
};

DriveOutcome drive(DemState& s, Real stress, Real amplitude, Real omega, int periods,
                   int samples_per_period = 50) {
  protocols::AcStepParams p;
  p.stress = stress;
  p.amplitude = amplitude;
  p.omega = omega;
  p.periods = periods;
  p.averaging_periods = std::max(1, periods / 2);
  p.samples_per_period = samples_per_period;
  protocols::StageContext ctx;
  ctx.threads = 2;
  DriveOutcome o;
  try {
    o.record = protocols::run_ac_step(s, p, ctx);
  } catch (const NumericalError& e) {
    o.error = e.what();
  }
  o.max_overlap = max_relative_overlap(s);
  return o;
}

Real mean(const std::vector<Real>& v, std::size_t first = 0) {
  Real sum = 0;
  for (std::size_t k = first; k < v.size(); ++k) sum += v[k];
  return v.size() > first ? sum / Real(v.size() - first) : 0;
}

/// A completed drive must have finite series and no overlap at the limit; where the drive is
/// gentle enough for the confinement to survive it (stress_tolerance > 0), the bottom wall must
/// have held the confining stress on average over the second half. Where it is not, the figures
/// report the stress it did hold.
void expect_sane(const DriveOutcome& o, Real stress, Real stress_tolerance) {
  ASSERT_FALSE(o.error) << *o.error;
  const protocols::AcStepRecord& r = o.record;
  ASSERT_FALSE(r.time.empty());
  for (const auto* series : {&r.layer_height, &r.bottom_stress, &r.top_stress, &r.total_kinetic,
                             &r.coordination, &r.bottom_y, &r.top_y})
    EXPECT_TRUE(all_finite(*series));
  EXPECT_LT(o.max_overlap, 0.1);
  if (stress_tolerance > 0) {
    EXPECT_NEAR(mean(r.bottom_stress, r.time.size() / 2) / stress, 1.0, stress_tolerance);
  }
}

std::string drive_figures(const DriveOutcome& o, Real stress) {
  const protocols::AcStepRecord& r = o.record;
  const auto [zmin, zmax] = std::minmax_element(r.coordination.begin(), r.coordination.end());
  return msg("mean bottom stress ", mean(r.bottom_stress, r.time.size() / 2) / stress,
             " of target; Z in [", *zmin, ", ", *zmax, "]; max overlap ", o.max_overlap,
             " r; peak KE ", *std::max_element(r.total_kinetic.begin(), r.total_kinetic.end()),
             " J");
}

void friction_extremes(const std::vector<std::pair<Real, Real>>& cases, int periods,
                       std::int64_t count) {
  const Real stress = 6.95e5;  // the paper's friction study
  const DemState prepared = protocols::testing::prepared_sample(stress, count);
  for (const auto& [mu_s, mu_r] : cases) {
    DemState s = prepared;
    protocols::override_friction(s, mu_s);
    s.material.rolling_friction = mu_r;
    // The sample was prepared with mu_s = 0.22: with other friction it settles to another
    // packing (without friction a denser one), under the preparation's servo, before the drive.
    protocols::RelaxationParams settle;
    settle.stress = stress;
    settle.duration = 5e-3;
    settle.servo.gain_p = 0.05;
    protocols::StageContext ctx;
    ctx.threads = 2;
    protocols::run_relaxation(s, settle, ctx);
    const DriveOutcome o = drive(s, stress, 1e-6, 1e5, periods);
    expect_sane(o, stress, 0.1);
    report(msg("mu_s = ", mu_s, ", mu_r = ", mu_r, " (695 kPa, A = 1e-6 m, omega = 1e5 rad/s)"),
           "completes", o.error ? *o.error : drive_figures(o, stress));
  }
}

TEST(StabilityQuick, ExtremeFriction) {
  friction_extremes({{1000, 0.1}}, 2, 60);
}

TEST(StabilityHeavy, ExtremeFriction) {
  friction_extremes({{0, 0}, {0, 0.1}, {50, 0}, {50, 0.1}, {1000, 0}, {1000, 0.1}}, 10, 150);
}

void largest_drive_at_lowest_stress(Real omega, int periods, std::int64_t count) {
  const Real stress = 1e4;
  DemState s = protocols::testing::prepared_sample(stress, count);
  const DriveOutcome o = drive(s, stress, 6e-5, omega, periods);
  // Beads may lose every contact: the drive strain is percent-level. What must hold is a clean
  // run (finite, no overlap at the limit); the stress can only be held on average loosely.
  ASSERT_FALSE(o.error) << *o.error;
  for (const auto* series : {&o.record.layer_height, &o.record.bottom_stress,
                             &o.record.total_kinetic, &o.record.coordination})
    EXPECT_TRUE(all_finite(*series));
  EXPECT_LT(o.max_overlap, 0.1);
  report(msg("A = 6e-5 m at 10 kPa (omega = ", omega, " rad/s, ", periods, " periods)"),
         "completes", drive_figures(o, stress));
}

TEST(StabilityQuick, LargestDriveAtLowestStress) {
  largest_drive_at_lowest_stress(6.2e4, 3, 60);
}

TEST(StabilityHeavy, LargestDriveAtLowestStress) {
  largest_drive_at_lowest_stress(6.2e3, 5, 150);
  largest_drive_at_lowest_stress(6.2e4, 20, 150);
}

void highest_stress(int periods, std::int64_t count) {
  const Real stress = 1.438e6;
  DemState s = protocols::testing::prepared_sample(stress, count);
  const Real prepared_overlap = max_relative_overlap(s);
  const DriveOutcome o = drive(s, stress, 1e-7, 1e5, periods);
  expect_sane(o, stress, 0.05);
  report("sigma = 1438 kPa (prepared, then driven A = 1e-7 m)", "completes",
         msg("prepared max overlap ", prepared_overlap, " r; ", drive_figures(o, stress)));
}

TEST(StabilityQuick, HighestStress) {
  highest_stress(2, 60);
}

TEST(StabilityHeavy, HighestStress) {
  highest_stress(20, 150);
}

/// Amplitude of a + b t + A sin(w t + phi) fitted by least squares at times `t`.
Real sine_amplitude(const std::vector<Real>& t, const std::vector<Real>& y, Real omega) {
  Eigen::MatrixXd a(t.size(), 4);
  Eigen::VectorXd b(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    a.row(Eigen::Index(k)) << 1.0, t[k] - t[0], std::sin(omega * t[k]), std::cos(omega * t[k]);
    b(Eigen::Index(k)) = y[k];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return std::hypot(c(2), c(3));
}

void highest_frequency(int periods, std::int64_t count) {
  const Real stress = 1e5, omega = 6.2e5;
  DemState s = protocols::testing::prepared_sample(stress, count);
  const Real dt = s.settings.dt;
  const DriveOutcome o = drive(s, stress, 1e-7, omega, periods, 50);
  // This drive does not keep the confinement of a small sample (docs/stability.md): the stress
  // is reported, not required.
  expect_sane(o, stress, 0);
  // 50 samples per period of 1.01e-5 s is one sample per 2.53 steps: samples sit on the nearest
  // step, so they are 2 or 3 steps apart. The fit of the layer height at the true sample times
  // and at the uniform grid the analysis assumes measure what that costs.
  const protocols::AcStepRecord& r = o.record;
  const Real interval = 2 * std::numbers::pi / omega / 50;
  Real jitter = 0;
  std::vector<Real> uniform(r.time.size());
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    uniform[k] = r.start_time + Real(k + 1) * interval;
    jitter = std::max(jitter, std::abs(r.time[k] - uniform[k]) / interval);
  }
  const Real true_times = sine_amplitude(r.time, r.layer_height, omega);
  const Real grid = sine_amplitude(uniform, r.layer_height, omega);
  EXPECT_LE(jitter, 0.5 * dt / interval + 1e-9);
  EXPECT_NEAR(grid / true_times, 1.0, 0.05);
  report("omega = 6.2e5 rad/s at 50 samples per period (1e5 Pa, A = 1e-7 m)", "completes",
         msg(interval / dt, " steps per sample; sample times off the uniform grid by <= ", jitter,
             " interval; layer amplitude on the grid / at the true times = ", grid / true_times,
             "; ", drive_figures(o, stress)));
}

TEST(StabilityQuick, HighestFrequency) {
  highest_frequency(4, 60);
}

TEST(StabilityHeavy, HighestFrequency) {
  // Over 100 periods the 2.5 mm sample loses much of its confinement (docs/stability.md): the
  // stress is reported, not required.
  highest_frequency(100, 150);
  // The same drive 6.2 times slower, as a control.
  DemState s = protocols::testing::prepared_sample(1e5, 150);
  const DriveOutcome o = drive(s, 1e5, 1e-7, 1e5, 100);
  expect_sane(o, 1e5, 0);
  report("control: omega = 1e5 rad/s, 100 periods (1e5 Pa, A = 1e-7 m)", "completes",
         drive_figures(o, 1e5));
}

// ---- preparation extremes ----------------------------------------------------------------------

void barely_jammed(Real stress, std::int64_t count) {
  DemState s = protocols::testing::prepared_sample(stress, count);
  const dem::ContactCounts c = dem::count_contacts(s);
  const dem::WallStresses w = dem::wall_stresses(s);
  ASSERT_TRUE(all_finite(s));
  EXPECT_LT(max_relative_overlap(s), 0.1);
  // At this stress the walls touch intermittently (the instantaneous stress jumps between 0 and
  // several times the target); the driven run below checks the average.
  // A 1e-7 m drive at 1e5 rad/s moves the wall at 1 cm/s, whose dynamic stress is of the order
  // of this confinement: the stress is reported, not required.
  const DriveOutcome o = drive(s, stress, 1e-7, 1e5, 4);
  expect_sane(o, stress, 0);
  report(msg("loose, barely jammed packing (", count, " beads compacted to ", stress, " Pa)"),
         "completes",
         msg("phi = ", dem::packing_fraction(s), ", Z = ", c.coordination(), " (without rattlers ",
             c.coordination_without_rattlers, "), top stress ", w.normal[1] / stress,
             " of target; then driven: ", drive_figures(o, stress)));
}

TEST(StabilityQuick, BarelyJammedPacking) {
  barely_jammed(1e3, 60);
}

TEST(StabilityHeavy, BarelyJammedPacking) {
  barely_jammed(1e3, 150);
  barely_jammed(1e2, 150);
}

/// The top wall's servo from random insertion (phi = 0.3): it approaches at v_max until it
/// touches a bead. With the paper's gain the wall then slows at once; with gain 1 it keeps
/// v_max until the stress nears the target, a piston driven at the servo's maximum speed.
void servo_at_max_speed(Real gain, Real max_speed, Real duration) {
  protocols::PackingResult packed =
      protocols::generate_packing(protocols::testing::small_packing(150, 3));
  DemState& s = packed.state;
  dem::ServoLaw servo;
  servo.target_stress = 1e5;
  servo.max_speed = max_speed;
  servo.gain_p = gain;
  s.walls[1].normal_law = servo;
  dem::Stepper stepper(s, 2);
  Real peak_overlap = 0, peak_speed = 0, peak_stress = 0;
  std::optional<std::string> error;
  const std::int64_t steps = std::llround(duration / s.settings.dt);
  for (std::int64_t done = 0; done < steps && !error; done += 100) {
    try {
      stepper.run(100);
    } catch (const NumericalError& e) {
      error = e.what();
    }
    peak_overlap = std::max(peak_overlap, max_relative_overlap(s));
    peak_speed = std::max(peak_speed, std::abs(s.walls[1].velocity_y));
    peak_stress = std::max(peak_stress, dem::wall_stresses(s).normal[1]);
  }
  ASSERT_TRUE(all_finite(s) || error);
  if (error) {
    expect_diagnosed(*error);
  } else {
    EXPECT_LT(peak_overlap, 0.1);
  }
  report(msg("servo wall at its maximum speed ", max_speed, " m/s (gain ", gain, ")"),
         error ? "stops with a diagnosed error" : "completes",
         error ? *error
               : msg("peak wall speed ", peak_speed, " m/s; peak overlap ", peak_overlap,
                     " r; peak stress ", peak_stress / 1e5, " of target"));
}

TEST(StabilityQuick, ServoWallAtMaximumSpeed) {
  servo_at_max_speed(0.02, 6, 2e-3);
  servo_at_max_speed(1, 6, 2e-3);
}

TEST(StabilityHeavy, ServoWallAtMaximumSpeed) {
  servo_at_max_speed(0.02, 6, 2e-2);
  servo_at_max_speed(1, 6, 2e-2);
  // Far above the paper's v_max: where does a piston at constant speed stop being stepped?
  servo_at_max_speed(1, 30, 5e-3);
  servo_at_max_speed(1, 100, 2e-3);
}

}  // namespace
}  // namespace gs::validation
