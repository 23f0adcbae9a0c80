// Oblique impacts and impacts with spin in the gross-sliding regime, against rigid-body impulse
// closed forms: Chung & Ooi (2011) test 4 (oblique impact on a wall, 5-85 deg) and tests 7-8
// (spheres with initial spin: two identical spheres; a small sphere on a large heavy one).
//
// While a contact slides throughout, the tangential impulse is mu times the normal one, and
// the normal impulse is (1 + e) m* v_n. Two corrections are taken from the independent
// damped-Hertz reference (support/damped_hertz.hpp), both exact properties of the contact law:
//  * friction is bounded by mu |F_n| with the damped F_n, which turns attractive at the end of a
//    damped contact, so the sliding impulse is mu kappa (1 + e) m* v_n with kappa = integral of
//    |F_n| over integral of F_n (kappa = 1.00008 at e = 0.98, 1.067 at e = 0.5);
//  * the lever arm is R - delta/2, so spins use R - <delta>/2 with the |F_n|-weighted mean overlap.
// Walls are of the bead material (Y* as for two beads, R* = R, m* = m); none of the impulse
// closed forms depends on the wall's stiffness, only kappa and <delta> do, through Y*.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "dem/stepper.hpp"
#include "support/damped_hertz.hpp"
#include "support/impact_rig.hpp"
#include "support/regression.hpp"
#include "support/report.hpp"
#include "support/tolerance.hpp"

namespace gs::validation {
namespace {

constexpr double kClosedFormTolerance = 5e-3;
constexpr double kStepsPerContact = 200;       // dt = t_c / 200 with the elastic Hertz t_c of v_n
constexpr double kRegressionTolerance = 1e-9;  // vs data/validation/impact_oblique.json

::testing::AssertionResult recorded(const std::string& key, double value) {
  return matches_recorded("impact_oblique", key, value, kRegressionTolerance);
}

dem::Material frictional_material(double youngs, double poisson, double density, double friction,
                                  double restitution) {
  dem::Material m;
  m.youngs_modulus = youngs;
  m.poisson_ratio = poisson;
  m.density = density;
  m.friction = friction;
  m.rolling_friction = 0;
  m.restitution = restitution;
  m.air_damping = 0;
  return m;
}

/// Sliding corrections of one impact: kappa and the mean lever reduction <delta>/2 [m].
struct SlidingCorrections {
  double kappa;
  double mean_half_overlap;
};

SlidingCorrections sliding_corrections(double restitution, double y_eff, double r_eff, double m_eff,
                                       double v_n) {
  const DampedHertzReference ref = damped_hertz_reference(restitution);
  return {ref.abs_impulse / ref.net_impulse,
          0.5 * ref.mean_overlap * hertz_scales(y_eff, r_eff, m_eff, v_n).length};
}

// ---------------------------------------------------------------------------------------------
// Test 4: alumina sphere (R = 2.5 mm, E = 380 GPa, nu = 0.23, rho = 4000, mu = 0.092, e = 0.98)
// at 3.9 m/s on a wall, incidence theta from the wall normal. Aluminium alloy (E = 70 GPa,
// nu = 0.33, rho = 2700) is the paper's second material.

struct Test4Material {
  const char* name;
  double youngs, poisson, density;
};

struct Test4Case {
  Test4Material material;
  double angle_deg;
};

class ChungOoiTest4 : public ::testing::TestWithParam<Test4Case> {};

TEST_P(ChungOoiTest4, ReboundInGrossSlidingMatchesImpulseClosedForm) {
  const Test4Case c = GetParam();
  const double r = 0.0025, v = 3.9, mu = 0.092, e = 0.98;
  const double theta = c.angle_deg * std::numbers::pi / 180.0;
  const double v_n = v * std::cos(theta), v_t = v * std::sin(theta);
  const Test4Material& mat = c.material;
  const double y_eff = effective_youngs_same_material(mat.youngs, mat.poisson);
  const double m = sphere_mass(r, mat.density), inertia = sphere_inertia(r, mat.density);
  const double dt = hertz_contact_duration(y_eff, r, m, v_n) / kStepsPerContact;

  dem::DemState s =
      sphere_above_floor(frictional_material(mat.youngs, mat.poisson, mat.density, mu, e),
                         {r, mat.density, Vec3(v_t, -v_n, 0)}, 1.5 * v_n * dt, dt);
  dem::Stepper stepper(s, 1);
  const ContactRecord rec = follow_contact(
      stepper, floor_overlap, [](const dem::DemState& st) { return st.particles.force[0].y(); },
      4 * kStepsPerContact);
  ASSERT_TRUE(rec.completed);
  const Vec3 v_out = s.particles.velocity[0], w_out = s.particles.angular_velocity[0];

  const SlidingCorrections corr = sliding_corrections(e, y_eff, r, m, v_n);
  const double j_t = mu * corr.kappa * (1 + e) * m * v_n;  // tangential impulse if sliding
  // Slip of the contact point stops when v_t - J (1/m + R^2/I) = v_t - 7/2 J/m reaches 0.
  const bool gross_sliding = v_t > 3.5 * j_t / m * (1 + 1e-2);
  const std::string tag =
      std::string("test4_") + mat.name + "_" + std::to_string(int(c.angle_deg)) + "deg";
  report(tag + "_rel_err_normal_restitution", relative_error(v_out.y() / v_n, e));
  EXPECT_TRUE(near_relative("normal rebound ratio", v_out.y() / v_n, e, kClosedFormTolerance));
  // Motion stays in the x-y plane.
  EXPECT_EQ(v_out.z(), 0.0);
  EXPECT_EQ(w_out.x(), 0.0);
  EXPECT_EQ(w_out.y(), 0.0);

  const double dv_t = v_t - v_out.x();  // loss of tangential velocity
  EXPECT_TRUE(recorded(tag + "_vx_out", v_out.x()));
  EXPECT_TRUE(recorded(tag + "_vy_out", v_out.y()));
  EXPECT_TRUE(recorded(tag + "_wz_out", w_out.z()));
  if (gross_sliding) {
    const double dv_closed = mu * (1 + e) * v_n;           // Chung & Ooi's closed form
    const double w_closed = 2.5 * mu * (1 + e) * v_n / r;  // 5 mu (1+e) v_n / (2R)
    const double w_exact = j_t * (r - corr.mean_half_overlap) / inertia;
    report(tag + "_rel_err_dv_t_vs_mu(1+e)v_n", relative_error(dv_t, dv_closed));
    report(tag + "_rel_err_spin_vs_5mu(1+e)v_n/2R", relative_error(-w_out.z(), w_closed));
    report(tag + "_rel_err_dv_t_vs_corrected", relative_error(dv_t, j_t / m));
    report(tag + "_rel_err_spin_vs_corrected", relative_error(-w_out.z(), w_exact));
    EXPECT_TRUE(near_relative("tangential velocity change", dv_t, j_t / m, kClosedFormTolerance));
    EXPECT_TRUE(near_relative("rebound spin", -w_out.z(), w_exact, kClosedFormTolerance));
    EXPECT_TRUE(near_relative("tangential velocity change (uncorrected closed form)", dv_t,
                              dv_closed, kClosedFormTolerance));
    EXPECT_TRUE(near_relative("rebound spin (uncorrected closed form)", -w_out.z(), w_closed,
                              kClosedFormTolerance));
  } else {
    // Sticking or micro-slip: no closed form, but Coulomb bounds the tangential impulse and the
    // spin keeps the sense of rolling forward.
    report(tag + "_tangential_restitution", v_out.x() / v_t);
    EXPECT_GT(dv_t, 0.0);
    EXPECT_LE(dv_t, j_t / m * (1 + kClosedFormTolerance));
    EXPECT_LT(w_out.z(), 0.0);
  }
}

std::vector<Test4Case> test4_cases() {
  const Test4Material alumina{"alumina", 3.8e11, 0.23, 4000};
  const Test4Material aluminium{"aluminium_alloy", 7.0e10, 0.33, 2700};
  std::vector<Test4Case> out;
  for (double angle = 5; angle < 90; angle += 10) {
    out.push_back({alumina, angle});
    out.push_back({aluminium, angle});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Angles, ChungOoiTest4, ::testing::ValuesIn(test4_cases()),
                         [](const auto& info) {
                           return std::string(info.param.material.name) + "_" +
                                  std::to_string(int(info.param.angle_deg)) + "deg";
                         });

// ---------------------------------------------------------------------------------------------
// Tests 7-8: aluminium alloy spheres (E = 70 GPa, nu = 0.33, rho = 2700, R = 0.1 m, mu = 0.4)
// approaching at 0.2 m/s with an initial spin about z, in the gross-sliding regime (spin large
// enough that the contact points slip throughout). Test 7: two identical spheres, both moving and
// spinning; test 8: a small sphere on one of radius 5 R and density 1000 rho, at rest.
//
// The paper uses e = 0.5. With this contact law (LIGGGHTS' tangential history, see
// tangential_history.hpp) the Coulomb cap applies to the spring part only: in the sticking
// branch the viscous term -gamma_t v_t is added uncapped, and at e = 0.5 the first steps of the
// contact stick (the damped F_n is large while the spring is still short) with |F_t| up to
// 7-23 mu |F_n|. The impulse closed form therefore does not exist at e = 0.5; it is checked at
// e = 1 and e = 0.98, and the e = 0.5 behaviour is characterised by
// StickingBranchAtHalfRestitution.

struct SpinCase {
  const char* name;
  double spin;         ///< initial omega_z of sphere a (and b in test 7) [rad/s]
  double restitution;  ///< [-]
  bool identical;      ///< test 7 (two identical spheres) or test 8 (small on large)
};

constexpr double kSpinYoungs = 7.0e10, kSpinPoisson = 0.33, kSpinDensity = 2700, kSpinMu = 0.4;
constexpr double kSpinSpeed = 0.2;

struct SpinImpact {
  dem::DemState state;
  Sphere a, b;
  double v_rel, m_a, m_b, i_a, i_b, y_eff, r_eff, m_eff, dt;
};

SpinImpact spin_impact(const SpinCase& c) {
  SpinImpact out;
  out.a = Sphere{0.1, kSpinDensity, Vec3(kSpinSpeed, 0, 0), Vec3(0, 0, c.spin)};
  out.b = c.identical ? Sphere{0.1, kSpinDensity, Vec3(-kSpinSpeed, 0, 0), Vec3(0, 0, c.spin)}
                      : Sphere{0.5, 1000 * kSpinDensity};
  out.v_rel = out.a.velocity.x() - out.b.velocity.x();
  out.m_a = sphere_mass(out.a.radius, out.a.density);
  out.m_b = sphere_mass(out.b.radius, out.b.density);
  out.i_a = sphere_inertia(out.a.radius, out.a.density);
  out.i_b = sphere_inertia(out.b.radius, out.b.density);
  out.y_eff = effective_youngs_same_material(kSpinYoungs, kSpinPoisson);
  out.r_eff = out.a.radius * out.b.radius / (out.a.radius + out.b.radius);
  out.m_eff = out.m_a * out.m_b / (out.m_a + out.m_b);
  out.dt = hertz_contact_duration(out.y_eff, out.r_eff, out.m_eff, out.v_rel) / kStepsPerContact;
  out.state = pair_along_x(
      frictional_material(kSpinYoungs, kSpinPoisson, kSpinDensity, kSpinMu, c.restitution), out.a,
      out.b, 1.5 * out.v_rel * out.dt, out.dt);
  return out;
}

class ChungOoiSpin : public ::testing::TestWithParam<SpinCase> {};

TEST_P(ChungOoiSpin, SlidingImpactWithSpinMatchesImpulseClosedForm) {
  const SpinCase c = GetParam();
  SpinImpact im = spin_impact(c);
  dem::DemState& s = im.state;
  dem::Stepper stepper(s, 1);
  const ContactRecord rec = follow_contact(
      stepper, pair_overlap, [](const dem::DemState& st) { return -st.particles.force[0].x(); },
      4 * kStepsPerContact);
  ASSERT_TRUE(rec.completed);

  const SlidingCorrections corr =
      sliding_corrections(c.restitution, im.y_eff, im.r_eff, im.m_eff, im.v_rel);
  const double j = kSpinMu * corr.kappa * (1 + c.restitution) * im.m_eff * im.v_rel;
  const double l_a = im.a.radius - corr.mean_half_overlap;
  const double l_b = im.b.radius - corr.mean_half_overlap;
  // Slip of a's contact point relative to b's (along +y) is w_a l_a + w_b l_b; it falls by
  // J (1/m_a + l_a^2/I_a + 1/m_b + l_b^2/I_b) over the contact and must stay positive.
  const double slip_in = im.a.spin.z() * l_a + im.b.spin.z() * l_b;
  const double slip_drop = j * (1 / im.m_a + l_a * l_a / im.i_a + 1 / im.m_b + l_b * l_b / im.i_b);
  ASSERT_GT(slip_in, 1.2 * slip_drop) << "case is not in gross sliding";

  // Friction on a is -J y at a's contact point (+l_a x), on b +J y at b's (-l_b x).
  const auto& p = s.particles;
  const double dw_a = p.angular_velocity[0].z() - im.a.spin.z();
  const double dw_b = p.angular_velocity[1].z() - im.b.spin.z();
  const double ratio = (p.velocity[1].x() - p.velocity[0].x()) / im.v_rel;
  const std::string tag = std::string(c.identical ? "test7_" : "test8_") + c.name;
  report(tag + "_rel_err_normal_restitution", relative_error(ratio, c.restitution));
  report(tag + "_rel_err_vy_a", relative_error(p.velocity[0].y(), -j / im.m_a));
  report(tag + "_rel_err_spin_a", relative_error(dw_a, -j * l_a / im.i_a));
  report(tag + "_rel_err_spin_a_vs_5mu(1+e)m*v/(2 m R)",
         relative_error(dw_a, -2.5 * kSpinMu * (1 + c.restitution) * im.m_eff * im.v_rel /
                                  (im.m_a * im.a.radius)));
  EXPECT_TRUE(near_relative("normal rebound ratio", ratio, c.restitution, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("v_y of a", p.velocity[0].y(), -j / im.m_a, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("v_y of b", p.velocity[1].y(), j / im.m_b, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("spin change of a", dw_a, -j * l_a / im.i_a, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("spin change of b", dw_b, -j * l_b / im.i_b, kClosedFormTolerance));
  EXPECT_TRUE(recorded(tag + "_vy_a", p.velocity[0].y()));
  EXPECT_TRUE(recorded(tag + "_dw_a", dw_a));
  EXPECT_TRUE(recorded(tag + "_rebound_ratio", ratio));
}

INSTANTIATE_TEST_SUITE_P(Spins, ChungOoiSpin,
                         ::testing::Values(SpinCase{"identical_w10_e1", 10, 1.0, true},
                                           SpinCase{"identical_w20_e1", 20, 1.0, true},
                                           SpinCase{"identical_w10_e098", 10, 0.98, true},
                                           SpinCase{"sizes_w10_e1", 10, 1.0, false},
                                           SpinCase{"sizes_w20_e1", 20, 1.0, false},
                                           SpinCase{"sizes_w10_e098", 10, 0.98, false}),
                         [](const auto& info) { return std::string(info.param.name); });

// At the paper's e = 0.5: while the contact slips, |F_t| = mu |F_n| exactly; the excess of the
// tangential impulse over the sliding closed form comes from the sticking steps, where the
// uncapped viscous term makes |F_t| exceed mu |F_n| (the reference model's behaviour).
TEST(ChungOoiSpinHalfRestitution, StickingBranchCarriesTheExcessImpulse) {
  for (const SpinCase c :
       {SpinCase{"identical_w6_e05", 6, 0.5, true}, SpinCase{"sizes_w20_e05", 20, 0.5, false}}) {
    SpinImpact im = spin_impact(c);
    dem::DemState& s = im.state;
    dem::Stepper stepper(s, 1);
    double j_t = 0, j_t_sticking = 0, j_abs_n = 0, j_abs_n_sticking = 0;
    double worst_slip_mismatch = 0, max_stick_ratio = 0;
    int sticking_steps = 0;
    bool touched = false;
    for (int k = 0; k < 4 * kStepsPerContact; ++k) {
      stepper.run(1);
      if (pair_overlap(s) <= 0) {
        if (touched) break;
        continue;
      }
      touched = true;
      // Normal and tangential parts about the current normal (it tilts as the spheres slide).
      const Vec3 n =
          s.box.minimum_image(s.particles.position[0] - s.particles.position[1]).normalized();
      const Vec3& f = s.particles.force[0];
      const double f_n = f.dot(n), f_t = (f - f_n * n).norm();
      j_t += f_t * im.dt;
      j_abs_n += std::abs(f_n) * im.dt;
      if (s.pairs.status[0] == dem::ContactStatus::slipping) {
        worst_slip_mismatch =
            std::max(worst_slip_mismatch, relative_error(f_t, kSpinMu * std::abs(f_n)));
      } else {
        ++sticking_steps;
        j_t_sticking += f_t * im.dt;
        j_abs_n_sticking += std::abs(f_n) * im.dt;
        max_stick_ratio = std::max(max_stick_ratio, f_t / (kSpinMu * std::abs(f_n)));
      }
    }
    const double j_closed = kSpinMu * (1 + c.restitution) * im.m_eff * im.v_rel;
    const std::string tag = std::string(c.identical ? "test7_" : "test8_") + c.name;
    report(tag + "_sticking_steps", sticking_steps);
    report(tag + "_max_sticking_Ft_over_mu_Fn", max_stick_ratio);
    report(tag + "_tangential_impulse_over_mu(1+e)m*v", j_t / j_closed);
    report(tag + "_tangential_impulse_over_mu_int|Fn|", j_t / (kSpinMu * j_abs_n));
    EXPECT_LT(worst_slip_mismatch, 1e-12) << c.name;
    EXPECT_GT(sticking_steps, 0) << c.name;
    EXPECT_GT(max_stick_ratio, 2.0) << c.name;
    // The whole excess over mu int |F_n| comes from the sticking steps, and it is not small.
    const double excess = j_t - kSpinMu * j_abs_n;
    EXPECT_TRUE(
        near_relative("excess impulse", excess, j_t_sticking - kSpinMu * j_abs_n_sticking, 1e-9))
        << c.name;
    EXPECT_GT(excess / (kSpinMu * j_abs_n), 0.02) << c.name;
    EXPECT_TRUE(recorded(tag + "_tangential_impulse", j_t));
  }
}

}  // namespace
}  // namespace gs::validation
