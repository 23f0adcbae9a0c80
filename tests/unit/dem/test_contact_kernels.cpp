// The contact term kernels of src/dem/contact against their formulas, evaluated independently.
// The kernels are written over lane sets (one source for every width); they are checked here on
// one lane (ScalarLanes), through Eigen adapters.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/contact/contact_model.hpp"
#include "dem/contact/hertz_normal.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/contact/rolling_cdt.hpp"
#include "dem/contact/tangential_history.hpp"
#include "dem/contact/viscoelastic_damping.hpp"
#include "dem/material.hpp"
#include "dem/simd/lanes_scalar.hpp"

namespace gs::dem {
namespace {

using L = ScalarLanes;
using V = L::V;

V3<V> lanes(const Vec3& a) {
  return {L::set1(a.x()), L::set1(a.y()), L::set1(a.z())};
}
Vec3 vec(const V3<V>& a) {
  return Vec3(a.x[0], a.y[0], a.z[0]);
}

struct Tangential {
  Vec3 force;
  bool slipping;
};

template <bool Damping>
Tangential tangential(Vec3& xi, const Vec3& v_t_rel, const Vec3& n, Real dt, Real k_t, Real gamma_t,
                      Real friction, Real normal_force) {
  V3<V> history = lanes(xi);
  L::Mask slipping;
  const V3<V> f = tangential_history<L, Damping>(history, lanes(v_t_rel), lanes(n), L::set1(dt),
                                                 L::set1(k_t), L::set1(gamma_t), L::set1(friction),
                                                 L::set1(normal_force), L::all(), slipping);
  xi = vec(history);
  return {vec(f), L::bits(slipping) != 0};
}

Vec3 rolling(const Vec3& w, const Vec3& n, Real mu_r, Real f_n, Real lever) {
  return vec(rolling_torque<L>(lanes(w), lanes(n), L::set1(mu_r), L::set1(f_n), L::set1(lever)));
}

TEST(HertzNormal, ForceStiffnessAndEnergyFollowTheFormula) {
  const double y = 3.4666e10, r = 1.5e-4;
  for (double d : {1e-9, 3.2e-7, 2e-6}) {
    const HertzNormal h = hertz_normal(y, r, d);
    const double f = 4.0 / 3.0 * y * std::sqrt(r) * std::pow(d, 1.5);
    EXPECT_NEAR(h.force, f, 1e-14 * f);
    EXPECT_NEAR(h.stiffness, f / d, 1e-14 * f / d);
    EXPECT_NEAR(h.sqrt_r_delta, std::sqrt(r * d), 1e-16);
    // U = integral of F dd = 8/15 Y* sqrt(R) d^(5/2)
    const double u = 8.0 / 15.0 * y * std::sqrt(r) * std::pow(d, 2.5);
    EXPECT_NEAR(hertz_energy(y, r, d), u, 1e-14 * u);
    // The law's form, from the contact's coefficient 4/3 Y* sqrt(R*).
    const HertzTerm<L> term = hertz_term<L>(L::set1(4.0 / 3.0 * y * std::sqrt(r)), L::set1(d));
    EXPECT_NEAR(term.force[0], f, 1e-14 * f);
    EXPECT_NEAR(term.stiffness[0], f / d, 1e-14 * f / d);
    EXPECT_EQ(term.sqrt_delta[0], std::sqrt(d));
  }
}

TEST(Mixing, EffectiveRadiusMassAndModuli) {
  EXPECT_DOUBLE_EQ(effective_radius(3e-4, 3e-4), 1.5e-4);
  EXPECT_DOUBLE_EQ(effective_radius(3e-4, 6e-4), 2e-4);
  EXPECT_DOUBLE_EQ(effective_mass(2.0, 2.0), 1.0);
  Material m;
  m.youngs_modulus = 65e9;
  m.poisson_ratio = 0.25;
  const ContactConstants c = make_contact_constants(m);
  // Two beads of one material: Y* = Y / (2 (1 - nu^2)), G* = Y / (4 (2 - nu)(1 + nu)).
  EXPECT_DOUBLE_EQ(c.effective_youngs, 65e9 / (2 * (1 - 0.0625)));
  EXPECT_DOUBLE_EQ(c.effective_shear, 65e9 / (4 * 1.75 * 1.25));
}

TEST(Damping, BetaAndRestitutionRoundTrip) {
  for (double e : {0.05, 0.2, 0.5, 0.9, 0.950097, 0.999}) {
    const double beta = damping_beta(e);
    EXPECT_LT(beta, 0);
    EXPECT_NEAR(restitution_from_beta(-beta), e, 1e-14);
  }
  EXPECT_EQ(damping_beta(1.0), 0.0);
  // e = exp(-pi beta / sqrt(1 - beta^2)) for the paper's beta = 0.0163, evaluated here.
  const double e_paper = std::exp(-std::numbers::pi * 0.0163 / std::sqrt(1 - 0.0163 * 0.0163));
  EXPECT_NEAR(restitution_from_beta(0.0163), e_paper, 1e-15);
  EXPECT_NEAR(e_paper, 0.9500746065, 1e-10);
  // gamma = -2 sqrt(5/6) beta sqrt(S m*)
  const double beta = damping_beta(0.5);
  Material m;
  m.restitution = 0.5;
  const double factor = make_contact_constants(m).damping_factor;
  EXPECT_DOUBLE_EQ(factor, -2 * std::sqrt(5.0 / 6.0) * beta);
  EXPECT_DOUBLE_EQ(damping_coefficient(factor, 4e5, 1e-7), factor * std::sqrt(4e5 * 1e-7));
}

TEST(Damping, MaterialDefaultIsThePapersBeta) {
  EXPECT_NEAR(-damping_beta(Material{}.restitution), 0.0163, 1e-10);
}

TEST(TangentialHistory, ProjectsOntoTheTangentPlaneWithoutRescaling) {
  const Vec3 n(0, 1, 0);
  Vec3 xi(2e-7, 5e-8, -1e-7);  // has a normal part left from a previous normal
  const Vec3 v(0.01, 0.02, 0.0);
  const double dt = 1e-6, k_t = 1e5;
  const Tangential r =
      tangential<false>(xi, v, n, dt, k_t, 0.0, /*friction=*/10.0, /*normal_force=*/1.0);
  // xi + v dt = (2.1e-7, 7e-8, -1e-7); projection drops y only.
  EXPECT_DOUBLE_EQ(xi.x(), 2e-7 + 1e-8);
  EXPECT_EQ(xi.y(), 0.0);
  EXPECT_DOUBLE_EQ(xi.z(), -1e-7);
  EXPECT_FALSE(r.slipping);
  EXPECT_EQ(r.force, Vec3(-k_t * xi));
}

TEST(TangentialHistory, SticksWithViscousTermBelowTheCoulombLimit) {
  const Vec3 n(0, 0, 1);
  Vec3 xi(1e-8, 0, 0);
  const Vec3 v(0.001, -0.002, 0);
  const double dt = 1e-7, k_t = 2e5, gamma_t = 3e-3;
  const Tangential r = tangential<true>(xi, v, n, dt, k_t, gamma_t, 0.5, 1.0);
  const Vec3 xi_expected = Vec3(1e-8, 0, 0) + v * dt;
  EXPECT_LT((xi - xi_expected).norm(), 1e-22);
  EXPECT_FALSE(r.slipping);
  EXPECT_LT((r.force - (-k_t * xi_expected - gamma_t * v)).norm(), 1e-18);
}

TEST(TangentialHistory, TruncatesToCoulombAndResetsTheSpring) {
  const Vec3 n(1, 0, 0);
  Vec3 xi(0, 3e-6, 4e-6);                        // |k_t xi| = 1 N
  const double k_t = 2e5, mu = 0.2, f_n = -2.0;  // |F_n| counts, whatever its sign: limit 0.4 N
  const Tangential r = tangential<true>(xi, Vec3::Zero(), n, 1e-7, k_t, /*gamma_t=*/1.0, mu, f_n);
  EXPECT_TRUE(r.slipping);
  EXPECT_NEAR(r.force.norm(), 0.4, 1e-15);
  // Direction kept, no viscous term, spring set to match the truncated force.
  EXPECT_LT((r.force.normalized() - Vec3(0, -0.6, -0.8)).norm(), 1e-15);
  EXPECT_LT((xi + r.force / k_t).norm(), 1e-21);
}

TEST(RollingTorque, OpposesTheRollingSpinWithTheCdtMagnitude) {
  const Vec3 n(0, 1, 0);
  const double mu_r = 0.01, f_n = 2.0, lever = 1.5e-4;
  const Vec3 w(3.0, 0, -4.0);  // perpendicular to n: pure rolling
  const Vec3 t = rolling(w, n, mu_r, f_n, lever);
  EXPECT_NEAR(t.norm(), mu_r * f_n * lever, 1e-18);
  EXPECT_LT((t.normalized() - w.normalized()).norm(), 1e-15);  // T_r || w; bead i gets -T_r
}

TEST(RollingTorque, RemovesTheTwistingPart) {
  const Vec3 n(0, 0, 1);
  const double mu_r = 0.1, f_n = 1.0, lever = 1.0;
  // Pure twist: nothing is left but the rounding of T_r (a build that fuses T_r's product into
  // the projection's subtraction keeps the product's rounding error, ~1e-17 of mu_r F_n lever).
  const Real scale = mu_r * f_n * lever;
  EXPECT_LT(rolling(Vec3(0, 0, 5.0), n, mu_r, f_n, lever).norm(), 1e-15 * scale);
  // Mixed spin: the torque is normalised by the full |w| and then loses its normal part.
  const Vec3 t = rolling(Vec3(3.0, 0, 4.0), n, mu_r, f_n, lever);
  EXPECT_LT(std::abs(t.z()), 1e-15 * scale);
  EXPECT_NEAR(t.x(), mu_r * f_n * lever * 3.0 / 5.0, 1e-16);
  EXPECT_EQ(t.y(), 0.0);
  EXPECT_EQ(rolling(Vec3::Zero(), n, mu_r, f_n, lever), Vec3::Zero());
}

TEST(ContactModel, SignsOfForceAndTorquesOnBothBeads) {
  // Bead i above j (n = +y), i sliding in +x relative to j: F_t on i along -x. The contact point
  // is at -l n from i and +l n from j, so T_i = (-l n) x F_t = l F_x z and
  // T_j = (l n) x (-F_t) = T_i.
  Material m;
  m.rolling_friction = 0;
  m.restitution = 1.0;
  const ContactConstants c = make_contact_constants(m);
  Vec3 xi = Vec3::Zero();
  const ContactCoefficients cc = pair_coefficients(c, 3e-4, 3e-4, 1e-7 * 2, 1e-7 * 2);
  const ContactResult r = evaluate_contact<ContactModel<true, false, false>>(
      c, cc, 1e-7, Vec3(0, 1, 0), 1e-7, Vec3(0.1, 0, 0), Vec3::Zero(), Vec3::Zero(), 2.9995e-4,
      2.9995e-4, 1.5e-4, xi);
  EXPECT_GT(r.force.y(), 0.0);
  EXPECT_LT(r.force.x(), 0.0);
  EXPECT_LT(r.torque_i.z(), 0.0);
  EXPECT_DOUBLE_EQ(r.torque_i.z(), 2.9995e-4 * r.force.x());
  EXPECT_DOUBLE_EQ(r.torque_j.z(), r.torque_i.z());
  EXPECT_EQ(select_model(c).index(), ModelVariant(ContactModel<true, false, false>{}).index());
}

}  // namespace
}  // namespace gs::dem
