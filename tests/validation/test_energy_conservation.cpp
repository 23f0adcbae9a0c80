// Energy conservation of the integrator with every dissipation off (restitution 1, no air
// damping, no rolling resistance), on a small dense packing of the paper's beads between fixed
// walls, periodic in x and z (30 beads compressed to 100 kPa by a damped servo run first).
//
// Frictionless: velocity Verlet is symplectic for the conservative Hertz force, so the total
// energy (dem::energy: kinetic, rotational, Hertz) stays within a bound that scales as dt^2;
// checked at dt, dt/2 and dt/4.
//
// Sticking friction (mu = 1e3): the Mindlin spring F_t = -k_t(delta) xi of the reference model
// is not the gradient of its energy 1/2 k_t |xi|^2, because k_t varies with the overlap, and the
// stored spring energy is dropped when a contact opens. The model itself therefore changes the
// energy by S = sum 1/2 (k_t,new - k_t,old) xi_new . xi_old over loading steps, minus
// 1/2 k_t |xi|^2 of each contact that opens (measured here: on a 1e6-step run with 0.05 m/s
// kicks these terms move the energy by tens of per cent). What the integrator must conserve is
// E - S; that balance is checked over a short window.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "support/packing_rig.hpp"
#include "support/report.hpp"

namespace gs::validation {
namespace {

constexpr double kDt = 8e-8;              // the paper's step [s]
constexpr std::int64_t kSteps = 1000000;  // at kDt: 0.08 s of simulated time
constexpr std::int64_t kSampleEvery = 1000;
constexpr double kKickSpeed = 0.05;  // random bead speeds added after the compression [m/s]

struct EnergyRecord {
  double max_deviation;  ///< max |E(t) - E(0)| / E(0) over the samples
  double rms_deviation;  ///< root mean square of (E(t) - E(0)) / E(0) over the samples
  double final_drift;    ///< (E(end) - E(0)) / E(0)
  double e0;             ///< [J]
};

class EnergyConservation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PackingRecipe recipe;
    recipe.count = 30;
    recipe.lx = recipe.lz = 1.7e-3;
    recipe.insert_height = 5e-3;
    recipe.compression_steps = 150000;
    packing_ = std::make_unique<dem::DemState>(compressed_packing(recipe));
  }
  static void TearDownTestSuite() { packing_.reset(); }

  /// The compressed packing with dissipation off, friction `friction`, fixed walls, time step
  /// dt, and random velocities of magnitude `kick` added.
  static dem::DemState conservative_packing(double dt, double friction, double kick) {
    dem::DemState s = *packing_;
    s.material.restitution = 1.0;
    s.material.air_damping = 0;
    s.material.rolling_friction = 0;
    s.material.friction = friction;
    s.walls[dem::top].normal_law = dem::FixedLaw{};
    s.settings.dt = dt;
    if (friction == 0) {
      // Without friction the histories are unused; clear them so that dem::energy, which counts
      // every stored spring, sees none.
      for (Vec3& xi : s.pairs.tangential_displacement) xi.setZero();
      for (auto& side : s.wall_contacts.tangential_displacement)
        for (Vec3& xi : side) xi.setZero();
    }
    const CounterRng rng(11, 1);
    for (std::size_t k = 0; k < s.particles.size(); ++k) {
      const Vec3 g(rng.uniform(3 * k) - 0.5, rng.uniform(3 * k + 1) - 0.5,
                   rng.uniform(3 * k + 2) - 0.5);
      s.particles.velocity[k] += kick * g.normalized();
    }
    s.forces_valid = false;
    return s;
  }

  /// Runs the frictionless packing at time step dt for `steps` steps.
  static EnergyRecord run_frictionless(double dt, std::int64_t steps) {
    dem::DemState s = conservative_packing(dt, 0.0, kKickSpeed);
    EnergyRecord rec{0, 0, 0, dem::energy(s).total()};
    dem::Stepper stepper(s, 1);
    double sum_sq = 0;
    std::int64_t samples = 0;
    for (std::int64_t done = 0; done < steps; done += kSampleEvery) {
      stepper.run(kSampleEvery);
      const double dev = (dem::energy(s).total() - rec.e0) / rec.e0;
      rec.max_deviation = std::max(rec.max_deviation, std::abs(dev));
      rec.final_drift = dev;
      sum_sq += dev * dev;
      ++samples;
    }
    rec.rms_deviation = std::sqrt(sum_sq / double(samples));
    return rec;
  }

  static std::unique_ptr<dem::DemState> packing_;
};

std::unique_ptr<dem::DemState> EnergyConservation::packing_;

TEST_F(EnergyConservation, FrictionlessEnergyStaysBoundedAndConvergesAsDtSquared) {
  const EnergyRecord full = run_frictionless(kDt, kSteps);
  const EnergyRecord half = run_frictionless(0.5 * kDt, 2 * kSteps);
  const EnergyRecord quarter = run_frictionless(0.25 * kDt, 4 * kSteps);
  report("energy_frictionless_rms_rel_deviation_dt_quarter", quarter.rms_deviation);
  report("energy_frictionless_max_rel_deviation_dt_quarter", quarter.max_deviation);
  report("energy_frictionless_E0_J", full.e0);
  report("energy_frictionless_max_rel_deviation_dt", full.max_deviation);
  report("energy_frictionless_final_rel_drift_dt", full.final_drift);
  report("energy_frictionless_max_rel_deviation_dt_half", half.max_deviation);
  report("energy_frictionless_final_rel_drift_dt_half", half.final_drift);
  report("energy_frictionless_rms_rel_deviation_dt", full.rms_deviation);
  report("energy_frictionless_rms_rel_deviation_dt_half", half.rms_deviation);
  report("energy_frictionless_deviation_ratio_dt_over_dt_half",
         full.max_deviation / half.max_deviation);
  report("energy_frictionless_rms_ratio_dt_over_dt_half", full.rms_deviation / half.rms_deviation);
  report("energy_frictionless_rms_ratio_dt_over_dt_quarter",
         full.rms_deviation / quarter.rms_deviation);
  // Bounds: about twice the largest measured (1.3e-3, 6.8e-4, 7.5e-5; sampled every 1000 steps).
  EXPECT_LT(full.max_deviation, 3e-3);
  EXPECT_LT(half.max_deviation, 1.5e-3);
  EXPECT_LT(quarter.max_deviation, 3e-4);
  // Convergence over a factor 4 in dt: second order divides the error by 16, first order by 4.
  // A single halving is not a reliable test here: trajectories of this chaotic packing at
  // different dt separate within a few thousand steps, and the deviation is dominated by the few
  // hardest collisions of each run, so the dt / (dt/2) ratio was measured anywhere from 1.6 to 3.4
  // on packings differing by rounding only, while dt / (dt/4) was 22 (RMS) on the same runs.
  EXPECT_GT(full.rms_deviation / quarter.rms_deviation, 8.0);
}

TEST_F(EnergyConservation, LargerTimeStepsStayStableWithSecondOrderEnergyError) {
  // The sweeps' time step may be raised (the `dt` of a sweep group, docs/accuracy.md): at 2 and
  // 4 times the paper's step the same packing, run for the same simulated time, must neither
  // blow up (the stepper's guards throw on a runaway overlap or a non-finite value) nor lose
  // more energy than second order allows from the error at the paper's step.
  const EnergyRecord full = run_frictionless(kDt, kSteps / 4);
  const EnergyRecord twice = run_frictionless(2 * kDt, kSteps / 8);
  const EnergyRecord four = run_frictionless(4 * kDt, kSteps / 16);
  report("energy_frictionless_max_rel_deviation_2dt", twice.max_deviation);
  report("energy_frictionless_max_rel_deviation_4dt", four.max_deviation);
  report("energy_frictionless_final_rel_drift_2dt", twice.final_drift);
  report("energy_frictionless_final_rel_drift_4dt", four.final_drift);
  for (const EnergyRecord* r : {&twice, &four}) ASSERT_TRUE(std::isfinite(r->max_deviation));
  // Second order: 4 and 16 times the error at dt, with a factor 2 for the chaotic spread of the
  // hardest collisions (see the convergence test above).
  EXPECT_LT(twice.max_deviation, 2 * 4 * std::max(full.max_deviation, 1.5e-3));
  EXPECT_LT(four.max_deviation, 2 * 16 * std::max(full.max_deviation, 1.5e-3));
}

/// Spring stiffness and history of every touching contact, indexed i n + j for pairs and
/// n^2 + side n + k for bead k on a wall.
struct SpringSnapshot {
  std::vector<double> k_t;
  std::vector<Vec3> xi;
};

SpringSnapshot springs(const dem::DemState& s) {
  const auto& p = s.particles;
  const std::size_t n = p.size();
  const double nu = s.material.poisson_ratio, y = s.material.youngs_modulus;
  const double g_eff = 1.0 / (2.0 * 2.0 * (2.0 - nu) * (1.0 + nu) / y);  // G* of two beads
  SpringSnapshot out{std::vector<double>(n * n + 2 * n, 0.0),
                     std::vector<Vec3>(n * n + 2 * n, Vec3::Zero())};
  for (std::size_t c = 0; c < s.pairs.size(); ++c) {
    if (s.pairs.status[c] == dem::ContactStatus::open) continue;
    const std::size_t i = s.pairs.i[c], j = s.pairs.j[c];
    const double overlap =
        p.radius[i] + p.radius[j] - s.box.minimum_image(p.position[i] - p.position[j]).norm();
    const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    out.k_t[i * n + j] = 8 * g_eff * std::sqrt(r_eff * std::max(overlap, 0.0));
    out.xi[i * n + j] = s.pairs.tangential_displacement[c];
  }
  for (int side = 0; side < 2; ++side)
    for (std::size_t k = 0; k < n; ++k) {
      if (s.wall_contacts.status[side][k] == dem::ContactStatus::open) continue;
      const double normal_y = side == 0 ? 1.0 : -1.0;
      const double overlap = p.radius[k] - normal_y * (p.position[k].y() - s.walls[side].y);
      out.k_t[n * n + side * n + k] = 8 * g_eff * std::sqrt(p.radius[k] * std::max(overlap, 0.0));
      out.xi[n * n + side * n + k] = s.wall_contacts.tangential_displacement[side][k];
    }
  return out;
}

TEST_F(EnergyConservation, StickingFrictionConservesEnergyUpToTheModelSourceTerms) {
  // The packing keeps the tangential springs of its compression, so it starts in equilibrium.
  dem::DemState s = conservative_packing(kDt, 1e3, 1e-3);
  dem::Stepper stepper(s, 1);
  stepper.evaluate_forces();
  const double e0 = dem::energy(s).total();
  SpringSnapshot before = springs(s);
  double source_loading = 0, source_opening = 0, worst_residual = 0, worst_deviation = 0;
  std::int64_t slipping = 0;
  for (int step = 0; step < 20000; ++step) {
    stepper.run(1);
    const SpringSnapshot after = springs(s);
    for (std::size_t c = 0; c < after.k_t.size(); ++c) {
      if (before.k_t[c] == 0) continue;
      if (after.k_t[c] == 0)
        source_opening -= 0.5 * before.k_t[c] * before.xi[c].squaredNorm();
      else
        source_loading += 0.5 * (after.k_t[c] - before.k_t[c]) * after.xi[c].dot(before.xi[c]);
    }
    before = after;
    for (dem::ContactStatus st : s.pairs.status) slipping += st == dem::ContactStatus::slipping;
    const double dev = (dem::energy(s).total() - e0) / e0;
    worst_deviation = std::max(worst_deviation, std::abs(dev));
    worst_residual =
        std::max(worst_residual, std::abs(dev - (source_loading + source_opening) / e0));
  }
  report("energy_sticking_max_rel_deviation_20k_steps", worst_deviation);
  report("energy_sticking_source_loading_rel", source_loading / e0);
  report("energy_sticking_source_opening_rel", source_opening / e0);
  report("energy_sticking_max_rel_residual_after_sources", worst_residual);
  report("energy_sticking_slipping_contact_steps", double(slipping));
  EXPECT_LT(worst_residual, 1e-4);
}

}  // namespace
}  // namespace gs::validation
