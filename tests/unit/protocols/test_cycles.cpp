// Quasi-static cycles on an affine case with a closed-form stiffness, and rate consistency.

#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact/mixing.hpp"
#include "protocols/quasistatic.hpp"

namespace gs::protocols {
namespace {

/// Simple cubic stack: nx x nz columns of ny equal beads, each column a chain wall-bead-...-wall
/// preloaded by the force F. Frictionless, so the columns stay straight under compression.
struct Lattice {
  dem::DemState state;
  Real column_force, spacing_xz;
  int ny;
};

Lattice make_lattice(int nxz, int ny, Real radius, Real force) {
  Lattice l;
  l.ny = ny;
  l.column_force = force;
  dem::DemState& s = l.state;
  s.material.friction = 0;
  s.material.rolling_friction = 0;
  const dem::ContactConstants c = dem::make_contact_constants(s.material);
  // Hertz overlaps under F, from F = 4/3 Y* sqrt(R*) delta^(3/2).
  auto overlap = [&](Real r_eff) {
    return std::pow(3 * force / (4 * c.effective_youngs * std::sqrt(r_eff)), 2.0 / 3.0);
  };
  const Real d_bb = overlap(radius / 2), d_w = overlap(radius);
  l.spacing_xz = 2.2 * radius;
  s.box = dem::PeriodicBox(nxz * l.spacing_xz, nxz * l.spacing_xz);
  s.walls[0].y = 0;
  s.walls[1].y = 2 * (radius - d_w) + (ny - 1) * (2 * radius - d_bb);
  std::int64_t id = 0;
  for (int ix = 0; ix < nxz; ++ix)
    for (int iz = 0; iz < nxz; ++iz)
      for (int iy = 0; iy < ny; ++iy)
        s.particles.add(id++, radius, s.material.density,
                        Vec3((ix + 0.5) * l.spacing_xz, radius - d_w + iy * (2 * radius - d_bb),
                             (iz + 0.5) * l.spacing_xz));
  return l;
}

TEST(QuasiStaticCycles, LatticeCompressionSlopeMatchesSeriesHertzStiffness) {
  const Real radius = 3e-4, force = 0.05;
  Lattice lat = make_lattice(4, 6, radius, force);
  dem::DemState& s = lat.state;
  const dem::ContactConstants c = dem::make_contact_constants(s.material);
  // Tangent stiffness dF/d delta = 3/2 F / delta for each contact of the chain, in series.
  auto tangent = [&](Real r_eff) {
    const Real d = std::pow(3 * force / (4 * c.effective_youngs * std::sqrt(r_eff)), 2.0 / 3.0);
    return 1.5 * force / d;
  };
  const Real compliance = (lat.ny - 1) / tangent(radius / 2) + 2 / tangent(radius);
  const Real l0 = s.walls[1].y - s.walls[0].y;
  const Real expected_slope = l0 / (lat.spacing_xz * lat.spacing_xz) / compliance;

  CycleParams p;  // default rule: paper strain amplitude, 20 transit times per leg
  StageContext ctx;
  ctx.threads = 2;
  const CycleSeries cyc = run_compression_cycle(s, p, ctx);
  ASSERT_GT(cyc.time.size(), 100u);
  // Least squares of sigma on -eps (compression positive), over the whole cycle.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(cyc.time.size());
  for (std::size_t k = 0; k < cyc.time.size(); ++k) {
    const double x = -cyc.strain[k], y = cyc.stress[k];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::cout << "lattice compression slope " << slope << " Pa, closed form " << expected_slope
            << " Pa, leg " << cyc.leg_time << " s, v_lid " << cyc.lid_speed
            << " m/s, inertial number " << cyc.inertial_number << "\n";
  EXPECT_NEAR(slope, expected_slope, 0.02 * expected_slope);
  EXPECT_LT(cyc.inertial_number, 1e-3);
  // The preload itself: sigma = F / a^2.
  EXPECT_NEAR(cyc.stress.front(), force / (lat.spacing_xz * lat.spacing_xz),
              1e-6 * force / (lat.spacing_xz * lat.spacing_xz));
}

}  // namespace
}  // namespace gs::protocols
