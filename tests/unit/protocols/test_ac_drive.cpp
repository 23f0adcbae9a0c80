// The AC-drive step: layer strain on an affine lattice below resonance, the bottom boundary's
// dynamic response against its closed form, confinement held (and lost, flagged) under a strong
// drive, and the layer's Z_c and SCR against an independent recount.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>

#include "dem/contact/mixing.hpp"
#include "protocols/ac_drive.hpp"
#include "sample_fixture.hpp"

namespace gs::protocols {
namespace {

/// Amplitude of the sine at omega in y(t) by least squares on {sin, cos, 1}.
double sine_amplitude(const std::vector<Real>& t, const std::vector<Real>& y, Real omega,
                      std::size_t first) {
  const std::size_t n = t.size() - first;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (std::size_t k = 0; k < n; ++k) {
    a(k, 0) = std::sin(omega * t[first + k]);
    a(k, 1) = std::cos(omega * t[first + k]);
    a(k, 2) = 1;
    b(k) = y[first + k];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return std::hypot(c(0), c(1));
}

/// 4 x 4 columns of 6 frictionless beads preloaded by `force` between two walls (see
/// test_cycles.cpp for the geometry).
struct Lattice {
  dem::DemState state;
  Real radius = 3e-4, force = 0.05, d_bb = 0, d_w = 0, spacing = 0;
  int nxz = 4, ny = 6;
  Real stress() const { return force / (spacing * spacing); }
};

Lattice affine_lattice() {
  Lattice l;
  dem::DemState& s = l.state;
  s.material.friction = 0;
  s.material.rolling_friction = 0;
  const dem::ContactConstants c = dem::make_contact_constants(s.material);
  auto overlap = [&](Real r_eff) {
    return std::pow(3 * l.force / (4 * c.effective_youngs * std::sqrt(r_eff)), 2.0 / 3.0);
  };
  l.d_bb = overlap(l.radius / 2);
  l.d_w = overlap(l.radius);
  l.spacing = 2.2 * l.radius;
  s.box = dem::PeriodicBox(l.nxz * l.spacing, l.nxz * l.spacing);
  s.walls[1].y = 2 * (l.radius - l.d_w) + (l.ny - 1) * (2 * l.radius - l.d_bb);
  for (int ix = 0; ix < l.nxz; ++ix)
    for (int iz = 0; iz < l.nxz; ++iz)
      for (int iy = 0; iy < l.ny; ++iy)
        s.particles.add(
            s.particles.size(), l.radius, s.material.density,
            Vec3((ix + 0.5) * l.spacing, l.radius - l.d_w + iy * (2 * l.radius - l.d_bb),
                 (iz + 0.5) * l.spacing));
  return l;
}

/// Complex amplitude of the sine at omega in y(t) over samples [first, end), least squares on
/// {sin, cos, 1, t}: y ~ Im(c exp(i omega t)) + a + b t (a servo wall may also creep).
std::complex<double> sine_phasor(const std::vector<Real>& t, const std::vector<Real>& y, Real omega,
                                 std::size_t first) {
  const std::size_t n = t.size() - first;
  const Real mid = 0.5 * (t[first] + t.back()), span = t.back() - t[first];
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (std::size_t k = 0; k < n; ++k) {
    a(k, 0) = std::sin(omega * t[first + k]);
    a(k, 1) = std::cos(omega * t[first + k]);
    a(k, 2) = 1;
    a(k, 3) = (t[first + k] - mid) / span;
    b(k) = y[first + k] - y[first];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  return {c(0), c(1)};
}

TEST(AcDrive, AffineLatticeLayerStrainFollowsDriveBelowResonance) {
  Lattice l = affine_lattice();
  dem::DemState& s = l.state;
  const Real l0 = s.walls[1].y;
  // Closed form of the quasi-static local strain: a bead-bead spacing s = 2R - d_bb changes by
  // dF / k_bb while the whole column changes by dF * C, C the chain's series compliance.
  const Real k_bb = 1.5 * l.force / l.d_bb, k_w = 1.5 * l.force / l.d_w;
  const Real compliance = (l.ny - 1) / k_bb + 2 / k_w;
  const Real local_over_drive = (1 / (k_bb * (2 * l.radius - l.d_bb))) / (compliance / l0);

  AcStepParams p;
  p.stress = l.stress();
  p.omega = 5e4;  // first lambda/2 mode near 6e5 rad/s: quasi-static to (omega/omega_1)^2 < 1 %
  p.amplitude = 2e-9;
  p.periods = 10;
  p.averaging_periods = 6;
  p.samples_per_period = 50;
  StageContext ctx;
  ctx.threads = 1;
  const AcStepRecord r = run_ac_step(s, p, ctx);
  ASSERT_EQ(r.time.size(), 500u);
  const std::size_t first = r.time.size() - 6 * 50;
  const double layer = sine_amplitude(r.time, r.layer_height, p.omega, first);
  double mean_layer = 0;
  for (std::size_t k = first; k < r.time.size(); ++k) mean_layer += r.layer_height[k];
  mean_layer /= double(r.time.size() - first);
  const double local_strain = layer / mean_layer;
  const double drive_strain = p.amplitude / l0;
  std::cout << "local strain " << local_strain << ", drive strain " << drive_strain
            << ", closed-form ratio " << local_over_drive << ", measured ratio "
            << local_strain / drive_strain << "\n";
  EXPECT_NEAR(local_strain / drive_strain, local_over_drive, 0.03 * local_over_drive);
  EXPECT_NEAR(r.drive_strain, drive_strain, 1e-3 * drive_strain);
  EXPECT_EQ(r.coordination.front(), 2.0);  // every layer bead touches its column neighbours
  EXPECT_TRUE(r.confined);
  EXPECT_NEAR(r.bottom_mean_stress, p.stress, 1e-3 * p.stress);
  EXPECT_NEAR(r.top_mean_stress, p.stress, 1e-3 * p.stress);
}

/// One step on the lattice with the given bottom boundary; returns the bottom wall's stress and
/// velocity phasors at omega.
struct WallResponse {
  std::complex<double> stress, velocity;
  Real target = 0;
};
WallResponse bottom_response(BottomBoundary kind, Real omega) {
  Lattice l = affine_lattice();
  AcStepParams p;
  p.stress = l.stress();
  p.omega = omega;
  p.amplitude = 2e-9;
  p.periods = 40;  // the servo's start-up transient has died out in the last 20
  p.averaging_periods = 20;
  p.samples_per_period = 50;
  p.boundary.kind = kind;
  StageContext ctx;
  const AcStepRecord r = run_ac_step(l.state, p, ctx);
  const std::size_t first = r.time.size() - 20 * 50;
  const std::complex<double> y = sine_phasor(r.time, r.bottom_y, omega, first);
  // v = dy/dt: the phasor times i omega.
  return {sine_phasor(r.time, r.bottom_stress, omega, first), std::complex<double>(0, omega) * y,
          p.stress};
}

TEST(AcDrive, ReferenceServoIsADashpotOfImpedanceSigmaOverKpVmax) {
  // v = v_max k_p (sigma_t - sigma) / sigma_t: at any frequency a dashpot whose impedance
  // sigma / v (stress over the velocity into the sample) is -sigma_t / (k_p v_max).
  const WallResponse w = bottom_response(BottomBoundary::reference_servo, 5e4);
  const BoundarySettings defaults;
  const Real impedance = w.target / (defaults.reference.gain_p * defaults.reference.max_speed);
  const std::complex<double> measured = w.stress / w.velocity;
  std::cout << "reference servo: impedance " << std::abs(measured) << " Pa s/m, closed form "
            << impedance << " Pa s/m\n";
  EXPECT_NEAR(std::abs(measured), impedance, 0.01 * impedance);
  EXPECT_NEAR(std::abs(std::arg(-measured)), 0.0, 0.02);  // in phase, with the sign of a dashpot
}

TEST(AcDrive, PeriodServoHoldsTheBottomWallStillAtTheDriveFrequency) {
  const WallResponse period = bottom_response(BottomBoundary::period_servo, 5e4);
  const WallResponse reference = bottom_response(BottomBoundary::reference_servo, 5e4);
  // The same stress oscillation drives both walls (the lattice responds quasi-statically)...
  EXPECT_NEAR(std::abs(period.stress), std::abs(reference.stress),
              0.05 * std::abs(reference.stress));
  // ...but the period servo's boxcar does not see it: its wall moves a thousand times less.
  std::cout << "bottom wall velocity at omega: period servo " << std::abs(period.velocity)
            << " m/s, reference servo " << std::abs(reference.velocity) << " m/s\n";
  EXPECT_LT(std::abs(period.velocity), 1e-3 * std::abs(reference.velocity));
}

TEST(AcDrive, LayerContactStatisticsEqualIndependentRecount) {
  dem::DemState s = testing::prepared_sample(1e5, 150, 4);
  AcStepParams p;
  p.stress = 1e5;
  p.omega = 2e5;
  p.amplitude = 2e-7;  // large enough to make some contacts slip
  p.periods = 4;
  p.averaging_periods = 2;
  p.samples_per_period = 10;
  // One drive whatever its confinement: a repeated drive tags its layer again, at its own start.
  p.boundary.repeat_unconfined = 0;
  StageContext ctx;
  ctx.threads = 2;
  // Tag the layer as the protocol does, at the step's start.
  const Real y0 = s.walls[0].y, ly = s.walls[1].y - s.walls[0].y;
  std::vector<char> layer(s.particles.size());
  for (std::size_t k = 0; k < layer.size(); ++k) {
    const Real y = s.particles.position[k].y();
    layer[k] = y >= y0 + 0.2 * ly && y < y0 + 0.4 * ly;
  }
  const AcStepRecord r = run_ac_step(s, p, ctx);
  // Recount at the final state from geometry (contacts) and the pair status (slip events).
  int ends = 0, beads = 0, contacts = 0, slipping = 0;
  for (std::size_t k = 0; k < layer.size(); ++k) beads += layer[k];
  const dem::Particles& b = s.particles;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Index i = s.pairs.i[k], j = s.pairs.j[k];
    const Real gap =
        s.box.minimum_image(b.position[i] - b.position[j]).norm() - b.radius[i] - b.radius[j];
    if (gap >= 0 || !(layer[i] || layer[j])) continue;
    ++contacts;
    ends += layer[i] + layer[j];
    if (s.pairs.status[k] == dem::ContactStatus::slipping) ++slipping;
  }
  EXPECT_EQ(r.layer_beads, beads);
  EXPECT_DOUBLE_EQ(r.coordination.back(), double(ends) / beads);
  EXPECT_DOUBLE_EQ(r.slipping_ratio.back(), double(slipping) / contacts);
  double max_scr = 0;
  for (double x : r.slipping_ratio) max_scr = std::max(max_scr, x);
  EXPECT_GT(max_scr, 0.0) << "the drive should make some contacts slip";
}

TEST(AcDrive, StrongDriveKeepsItsConfinementAndAWeakServoIsFlagged) {
  // A drive strain near 5e-5 compacts a small sample: the period servo must follow (repeating a
  // step whose averaging window a rearrangement burst spoilt) while the reference law at
  // k_p = 3e-4 (corner frequency below the drive) cannot, repeats or not.
  const dem::DemState prepared = testing::prepared_sample(1e5, 150, 4);
  for (BottomBoundary kind : {BottomBoundary::period_servo, BottomBoundary::reference_servo}) {
    dem::DemState s = prepared;
    AcStepParams p;
    p.stress = 1e5;
    p.amplitude = 1.5e-7;
    p.periods = 40;
    p.averaging_periods = 20;
    p.samples_per_period = 20;
    p.boundary.kind = kind;
    if (kind == BottomBoundary::reference_servo) p.boundary.repeat_unconfined = 0;
    StageContext ctx;
    ctx.threads = 2;
    const std::vector<AcStepRecord> steps = run_sweep(s, p, {1.2e5, 2.0e5, 2.8e5, 3.6e5}, ctx);
    int flagged = 0, drives = 0;
    double worst = 0;
    for (const AcStepRecord& r : steps) {
      flagged += r.confined ? 0 : 1;
      drives += r.drives;
      EXPECT_GE(r.drives, 1);
      const double drive_steps = p.periods * 2 * std::numbers::pi / r.omega / s.settings.dt;
      EXPECT_NEAR(double(r.dem_steps), r.drives * drive_steps, r.drives)
          << "every drive runs its N periods";
      worst = std::max(worst, std::abs(r.bottom_mean_stress / p.stress - 1));
      EXPECT_EQ(r.confined, std::abs(r.bottom_mean_stress - p.stress) <= 0.02 * p.stress);
    }
    std::cout << to_string(kind) << ": " << flagged << " of " << steps.size()
              << " steps flagged after " << drives << " drives, worst mean-stress error " << worst
              << "\n";
    if (kind == BottomBoundary::period_servo) {
      EXPECT_EQ(flagged, 0);
      EXPECT_LT(worst, 0.02);
    } else {
      EXPECT_GT(flagged, 0) << "the weak reference servo should lose the confinement";
    }
  }
}

}  // namespace
}  // namespace gs::protocols
