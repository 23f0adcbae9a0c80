// The AC-drive step: layer strain on an affine lattice below resonance, and the layer's Z_c and
// SCR against an independent recount.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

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

TEST(AcDrive, AffineLatticeLayerStrainFollowsDriveBelowResonance) {
  // 4 x 4 columns of 6 frictionless beads preloaded by F (see test_cycles.cpp for the geometry).
  const Real radius = 3e-4, force = 0.05;
  dem::DemState s;
  s.material.friction = 0;
  s.material.rolling_friction = 0;
  const dem::ContactConstants c = dem::make_contact_constants(s.material);
  auto overlap = [&](Real r_eff) {
    return std::pow(3 * force / (4 * c.effective_youngs * std::sqrt(r_eff)), 2.0 / 3.0);
  };
  const Real d_bb = overlap(radius / 2), d_w = overlap(radius), a = 2.2 * radius;
  const int nxz = 4, ny = 6;
  s.box = dem::PeriodicBox(nxz * a, nxz * a);
  s.walls[1].y = 2 * (radius - d_w) + (ny - 1) * (2 * radius - d_bb);
  for (int ix = 0; ix < nxz; ++ix)
    for (int iz = 0; iz < nxz; ++iz)
      for (int iy = 0; iy < ny; ++iy)
        s.particles.add(
            s.particles.size(), radius, s.material.density,
            Vec3((ix + 0.5) * a, radius - d_w + iy * (2 * radius - d_bb), (iz + 0.5) * a));
  const Real l0 = s.walls[1].y;
  // Closed form of the quasi-static local strain: a bead-bead spacing s = 2R - d_bb changes by
  // dF / k_bb while the whole column changes by dF * C, C the chain's series compliance.
  const Real k_bb = 1.5 * force / d_bb, k_w = 1.5 * force / d_w;
  const Real compliance = (ny - 1) / k_bb + 2 / k_w;
  const Real local_over_drive = (1 / (k_bb * (2 * radius - d_bb))) / (compliance / l0);

  AcStepParams p;
  p.stress = force / (a * a);
  p.omega = 5e4;  // first lambda/2 mode near 6e5 rad/s: quasi-static to (omega/omega_1)^2 < 1 %
  p.amplitude = 2e-9;
  p.periods = 10;
  p.averaging_periods = 6;
  p.samples_per_period = 50;
  p.servo.gain_p = 1e-4;  // servo time constant >> 1/omega, so the bottom wall holds still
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

}  // namespace
}  // namespace gs::protocols
