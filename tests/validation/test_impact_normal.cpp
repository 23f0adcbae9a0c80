// Normal impacts against closed forms: Chung & Ooi (2011, Granular Matter 13:643) tests 1-3 and
// the paper's own bead.
//
// Walls are made of the bead material (not rigid): a sphere-wall contact has Y* = Y/(2(1-nu^2)),
// R* = R and m* = m, and the closed forms below use these values. The impact speed v in the
// closed forms is the relative normal approach speed.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dem/stepper.hpp"
#include "support/damped_hertz.hpp"
#include "support/impact_rig.hpp"
#include "support/regression.hpp"
#include "support/report.hpp"
#include "support/tolerance.hpp"

namespace gs::validation {
namespace {

constexpr double kClosedFormTolerance = 5e-3;  // the 0.5 % target
constexpr double kStepsPerContact = 200;       // dt = t_c / 200 (elastic Hertz t_c)
// Test 3 runs at dt = t_c / 400: the damping force sees the half-step velocity (velocity Verlet
// as in LIGGGHTS), which makes the restitution error first order in dt; at e = 0.2 it is 0.63 %
// at t_c / 200 and 0.30 % at t_c / 400 (see RestitutionErrorIsFirstOrderInDt).
constexpr double kStepsPerContactDamped = 400;
// Against the values recorded in data/validation/impact_normal.json (a single impact is not
// chaotic: compiler and instruction-set changes move these by ~1e-14).
constexpr double kRegressionTolerance = 1e-9;

::testing::AssertionResult recorded(const std::string& key, double value) {
  return matches_recorded("impact_normal", key, value, kRegressionTolerance);
}

dem::Material elastic_material(double youngs, double poisson, double density, double friction) {
  dem::Material m;
  m.youngs_modulus = youngs;
  m.poisson_ratio = poisson;
  m.density = density;
  m.friction = friction;
  m.rolling_friction = 0;
  m.restitution = 1.0;
  m.air_damping = 0;
  return m;
}

double rebound_ratio_pair(const dem::DemState& s, double approach) {
  return (s.particles.velocity[1].x() - s.particles.velocity[0].x()) / approach;
}

TEST(Tolerance, RelativeWithFloor) {
  EXPECT_TRUE(near_relative("x", 1.004, 1.0, 5e-3));
  EXPECT_FALSE(near_relative("x", 1.006, 1.0, 5e-3));
  EXPECT_FALSE(near_relative("x", 1e-12, 0.0, 1e-3));
  EXPECT_TRUE(near_relative("x", 1e-12, 0.0, 1e-3, 1e-11));
  EXPECT_NEAR(relative_error(-2.2, -2.0), 0.1, 1e-15);
  EXPECT_EQ(relative_error(3.0, 0.0), 3.0);
}

TEST(DampedHertzReference, ElasticLimitMatchesClosedForms) {
  // In units L, T: x_max = (5/4)^(2/5) and t_c = 2.868265699 (9/16)^(-1/5).
  const DampedHertzReference ref = damped_hertz_reference(1.0);
  EXPECT_TRUE(near_relative("x_max", ref.max_overlap, std::pow(1.25, 0.4), 1e-7));
  EXPECT_TRUE(near_relative("t_c", ref.duration, 2.868265699 / std::pow(9.0 / 16.0, 0.2), 1e-6));
  EXPECT_TRUE(near_relative("e", ref.restitution, 1.0, 1e-7));
  EXPECT_TRUE(near_relative("impulse", ref.net_impulse, 2.0, 1e-6));
  EXPECT_TRUE(near_relative("F_max", ref.max_force, std::pow(1.25, 0.6), 1e-7));
}

TEST(DampedHertzReference, RestitutionIsReproducedByTheDamping) {
  // Property of gamma = 2 sqrt(5/6) |beta| sqrt(S_n m*) with the end-of-contact attraction kept:
  // the rebound ratio equals the requested e (to the accuracy of the integration).
  for (double e : {0.2, 0.5, 0.8, 0.95}) {
    const DampedHertzReference ref = damped_hertz_reference(e);
    EXPECT_TRUE(near_relative("e", ref.restitution, e, 1e-5)) << "e = " << e;
    EXPECT_TRUE(near_relative("impulse", ref.net_impulse, 1.0 + e, 1e-5)) << "e = " << e;
  }
}

struct Test1Case {
  const char* name;
  double youngs, poisson, density;
};

class ChungOoiTest1 : public ::testing::TestWithParam<Test1Case> {};

// Test 1: elastic normal impact of two identical spheres, R = 0.010 m, each moving at 10 m/s
// towards the other (relative approach 20 m/s), mu = 0.35 (irrelevant here). Glass and limestone
// are the paper's materials; alumina is added as the issue names it.
TEST_P(ChungOoiTest1, OverlapForceDurationMatchHertz) {
  const Test1Case c = GetParam();
  const double r = 0.010, v_each = 10.0, v = 2 * v_each;
  const double y_eff = effective_youngs_same_material(c.youngs, c.poisson);
  const double r_eff = 0.5 * r, m_eff = 0.5 * sphere_mass(r, c.density);
  const double d_max = hertz_max_overlap(y_eff, r_eff, m_eff, v);
  const double f_max = hertz_max_force(y_eff, r_eff, d_max);
  const double t_c = hertz_contact_duration(y_eff, r_eff, m_eff, v);
  const double dt = t_c / kStepsPerContact;

  dem::DemState s = pair_along_x(elastic_material(c.youngs, c.poisson, c.density, 0.35),
                                 {r, c.density, Vec3(v_each, 0, 0)},
                                 {r, c.density, Vec3(-v_each, 0, 0)}, 1.5 * v * dt, dt);
  s.settings.overlap_limit = 0.2;  // limestone reaches 9 % of R at 20 m/s
  dem::Stepper stepper(s, 1);
  const ContactRecord rec = follow_contact(
      stepper, pair_overlap, [](const dem::DemState& st) { return -st.particles.force[0].x(); },
      4 * kStepsPerContact);
  ASSERT_TRUE(rec.completed);
  const std::string tag = std::string("test1_") + c.name;
  report(tag + "_rel_err_max_overlap", relative_error(rec.max_overlap, d_max));
  report(tag + "_rel_err_max_force", relative_error(rec.max_force, f_max));
  report(tag + "_rel_err_duration", relative_error(rec.duration(), t_c));
  report(tag + "_restitution", rebound_ratio_pair(s, v));
  EXPECT_TRUE(near_relative("max overlap", rec.max_overlap, d_max, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("max force", rec.max_force, f_max, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("duration", rec.duration(), t_c, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("rebound ratio", rebound_ratio_pair(s, v), 1.0, kClosedFormTolerance));
  EXPECT_TRUE(recorded(tag + "_max_overlap", rec.max_overlap));
  EXPECT_TRUE(recorded(tag + "_max_force", rec.max_force));
  EXPECT_TRUE(recorded(tag + "_duration", rec.duration()));
  EXPECT_TRUE(recorded(tag + "_rebound_ratio", rebound_ratio_pair(s, v)));
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest1,
                         ::testing::Values(Test1Case{"glass", 4.8e10, 0.20, 2800},
                                           Test1Case{"limestone", 2.0e10, 0.25, 2500},
                                           Test1Case{"alumina", 3.8e11, 0.23, 4000}),
                         [](const auto& info) { return std::string(info.param.name); });

struct Test2Case {
  const char* name;
  double youngs, poisson, density;
};

class ChungOoiTest2 : public ::testing::TestWithParam<Test2Case> {};

// Test 2: elastic normal impact of a sphere (R = 0.10 m, 0.2 m/s) with a plane. Our plane is a
// wall of the sphere's material, so Y* = Y/(2(1-nu^2)), R* = R, m* = m.
TEST_P(ChungOoiTest2, SphereOnWallMatchesHertz) {
  const Test2Case c = GetParam();
  const double r = 0.10, v = 0.2;
  const double y_eff = effective_youngs_same_material(c.youngs, c.poisson);
  const double m = sphere_mass(r, c.density);
  const double d_max = hertz_max_overlap(y_eff, r, m, v);
  const double f_max = hertz_max_force(y_eff, r, d_max);
  const double t_c = hertz_contact_duration(y_eff, r, m, v);
  const double dt = t_c / kStepsPerContact;

  dem::DemState s = sphere_above_floor(elastic_material(c.youngs, c.poisson, c.density, 0),
                                       {r, c.density, Vec3(0, -v, 0)}, 1.5 * v * dt, dt);
  dem::Stepper stepper(s, 1);
  const ContactRecord rec = follow_contact(
      stepper, floor_overlap, [](const dem::DemState& st) { return st.particles.force[0].y(); },
      4 * kStepsPerContact);
  ASSERT_TRUE(rec.completed);
  const std::string tag = std::string("test2_") + c.name;
  report(tag + "_rel_err_max_overlap", relative_error(rec.max_overlap, d_max));
  report(tag + "_rel_err_max_force", relative_error(rec.max_force, f_max));
  report(tag + "_rel_err_duration", relative_error(rec.duration(), t_c));
  report(tag + "_restitution", s.particles.velocity[0].y() / v);
  EXPECT_TRUE(near_relative("max overlap", rec.max_overlap, d_max, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("max force", rec.max_force, f_max, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("duration", rec.duration(), t_c, kClosedFormTolerance));
  EXPECT_TRUE(
      near_relative("rebound ratio", s.particles.velocity[0].y() / v, 1.0, kClosedFormTolerance));
  EXPECT_TRUE(recorded(tag + "_max_overlap", rec.max_overlap));
  EXPECT_TRUE(recorded(tag + "_max_force", rec.max_force));
  EXPECT_TRUE(recorded(tag + "_duration", rec.duration()));
  EXPECT_TRUE(recorded(tag + "_rebound_ratio", s.particles.velocity[0].y() / v));
}

INSTANTIATE_TEST_SUITE_P(Materials, ChungOoiTest2,
                         ::testing::Values(Test2Case{"aluminium_alloy", 7.0e10, 0.30, 2699},
                                           Test2Case{"magnesium_alloy", 4.0e10, 0.35, 1800}),
                         [](const auto& info) { return std::string(info.param.name); });

struct FloorImpact {
  ContactRecord contact;
  double rebound_ratio;  ///< rebound over impact normal speed
};

/// A sphere of `mat` falls at speed v onto the floor with time step dt.
FloorImpact floor_impact(const dem::Material& mat, double r, double v, double dt,
                         std::int64_t max_steps) {
  dem::DemState s = sphere_above_floor(mat, {r, mat.density, Vec3(0, -v, 0)}, 1.5 * v * dt, dt);
  dem::Stepper stepper(s, 1);
  FloorImpact out;
  out.contact = follow_contact(
      stepper, floor_overlap, [](const dem::DemState& st) { return st.particles.force[0].y(); },
      max_steps);
  out.rebound_ratio = s.particles.velocity[0].y() / v;
  return out;
}

struct Test3Case {
  const char* name;
  double youngs, poisson, density, restitution;
};

dem::Material test3_material(const Test3Case& c) {
  dem::Material mat = elastic_material(c.youngs, c.poisson, c.density, 0);
  mat.restitution = c.restitution;
  return mat;
}

class ChungOoiTest3 : public ::testing::TestWithParam<Test3Case> {};

// Test 3: sphere (R = 2.5 mm, 3.9 m/s) on a wall with e = 0.2 .. 1. The rebound over impact speed
// must equal the requested e; the contact duration is compared with the damped-Hertz reference.
TEST_P(ChungOoiTest3, ReboundRatioEqualsRequestedRestitution) {
  const Test3Case c = GetParam();
  const double r = 0.0025, v = 3.9;
  const double y_eff = effective_youngs_same_material(c.youngs, c.poisson);
  const double m = sphere_mass(r, c.density);
  const double t_c = hertz_contact_duration(y_eff, r, m, v);
  const FloorImpact hit = floor_impact(test3_material(c), r, v, t_c / kStepsPerContactDamped,
                                       4 * kStepsPerContactDamped);
  ASSERT_TRUE(hit.contact.completed);
  const DampedHertzReference ref = damped_hertz_reference(c.restitution);
  const double t_ref = ref.duration * hertz_scales(y_eff, r, m, v).time;
  const std::string tag =
      std::string("test3_") + c.name + "_e" + std::to_string(int(std::lround(c.restitution * 10)));
  report(tag + "_rel_err_restitution", relative_error(hit.rebound_ratio, c.restitution));
  report(tag + "_rel_err_duration_vs_damped_reference",
         relative_error(hit.contact.duration(), t_ref));
  EXPECT_TRUE(
      near_relative("rebound ratio", hit.rebound_ratio, c.restitution, kClosedFormTolerance));
  EXPECT_TRUE(near_relative("duration", hit.contact.duration(), t_ref, kClosedFormTolerance));
  EXPECT_TRUE(recorded(tag + "_duration", hit.contact.duration()));
  EXPECT_TRUE(recorded(tag + "_rebound_ratio", hit.rebound_ratio));
}

std::vector<Test3Case> test3_cases() {
  std::vector<Test3Case> out;
  for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    out.push_back({"alumina", 3.8e11, 0.23, 4000, e});
    out.push_back({"cast_iron", 1.0e11, 0.25, 7000, e});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Restitution, ChungOoiTest3, ::testing::ValuesIn(test3_cases()),
                         [](const auto& info) {
                           return std::string(info.param.name) + "_e" +
                                  std::to_string(int(std::lround(info.param.restitution * 10)));
                         });

// The damping force is evaluated with the half-step velocity, so the restitution error of the
// scheme is first order in dt: halving dt must roughly halve it (ratio near 2, not 4).
TEST(ChungOoiTest3Convergence, RestitutionErrorIsFirstOrderInDt) {
  const Test3Case c{"alumina", 3.8e11, 0.23, 4000, 0.2};
  const double r = 0.0025, v = 3.9;
  const double t_c = hertz_contact_duration(effective_youngs_same_material(c.youngs, c.poisson), r,
                                            sphere_mass(r, c.density), v);
  double err[3];
  int k = 0;
  for (double steps : {200.0, 400.0, 800.0}) {
    const FloorImpact hit = floor_impact(test3_material(c), r, v, t_c / steps, 4 * steps);
    ASSERT_TRUE(hit.contact.completed);
    err[k++] = hit.rebound_ratio - c.restitution;
  }
  report("test3_e0.2_restitution_error_tc_over_200", err[0] / c.restitution);
  report("test3_e0.2_restitution_error_tc_over_400", err[1] / c.restitution);
  report("test3_e0.2_restitution_error_tc_over_800", err[2] / c.restitution);
  EXPECT_GT(err[0] / err[1], 1.6);
  EXPECT_LT(err[0] / err[1], 2.8);
  EXPECT_GT(err[1] / err[2], 1.6);
  EXPECT_LT(err[1] / err[2], 2.8);
}

// The paper's bead (r = 0.3 mm glass, material defaults: e = 0.9500746 from beta = 0.0163,
// friction and rolling resistance irrelevant for a head-on impact, air damping 1e-7 kg/s) at
// 1 m/s and the paper's dt = 8e-8 s, i.e. only ~23 steps per contact on a bead and ~30 on a wall.
// Tolerances here are what that step allows, not the 0.5 % target; the measured errors are
// reported.
constexpr double kPaperDt = 8e-8;
constexpr double kPaperStepTolerance = 1e-2;

TEST(PaperBead, ImpactOnBeadAtPaperStep) {
  const dem::Material mat;  // the paper's glass
  const double r = 3e-4, v = 1.0;
  const double y_eff = effective_youngs_same_material(mat.youngs_modulus, mat.poisson_ratio);
  const double m_eff = 0.5 * sphere_mass(r, mat.density);
  const double t_c = hertz_contact_duration(y_eff, 0.5 * r, m_eff, v);
  const DampedHertzReference ref = damped_hertz_reference(mat.restitution);
  const double t_ref = ref.duration * hertz_scales(y_eff, 0.5 * r, m_eff, v).time;

  dem::DemState s = pair_along_x(mat, {r, mat.density, Vec3(v, 0, 0)}, {r, mat.density},
                                 1.5 * v * kPaperDt, kPaperDt);
  dem::Stepper stepper(s, 1);
  const ContactRecord rec = follow_contact(
      stepper, pair_overlap, [](const dem::DemState& st) { return -st.particles.force[0].x(); },
      1000);
  ASSERT_TRUE(rec.completed);
  const double ratio = rebound_ratio_pair(s, v);
  report("paper_bead_pair_steps_per_contact", t_c / kPaperDt);
  report("paper_bead_pair_rel_err_duration_vs_elastic_hertz", relative_error(rec.duration(), t_c));
  report("paper_bead_pair_rel_err_duration_vs_damped_reference",
         relative_error(rec.duration(), t_ref));
  report("paper_bead_pair_rel_err_restitution", relative_error(ratio, mat.restitution));
  EXPECT_TRUE(near_relative("duration", rec.duration(), t_ref, kPaperStepTolerance));
  EXPECT_TRUE(near_relative("rebound ratio", ratio, mat.restitution, kPaperStepTolerance));
  EXPECT_TRUE(recorded("paper_bead_pair_duration", rec.duration()));
  EXPECT_TRUE(recorded("paper_bead_pair_rebound_ratio", ratio));
}

TEST(PaperBead, ImpactOnWallAtPaperStep) {
  const dem::Material mat;
  const double r = 3e-4, v = 1.0;
  const double y_eff = effective_youngs_same_material(mat.youngs_modulus, mat.poisson_ratio);
  const double m = sphere_mass(r, mat.density);
  const double t_c = hertz_contact_duration(y_eff, r, m, v);
  const DampedHertzReference ref = damped_hertz_reference(mat.restitution);
  const double t_ref = ref.duration * hertz_scales(y_eff, r, m, v).time;
  const FloorImpact hit = floor_impact(mat, r, v, kPaperDt, 1000);
  ASSERT_TRUE(hit.contact.completed);
  report("paper_bead_wall_steps_per_contact", t_c / kPaperDt);
  report("paper_bead_wall_rel_err_duration_vs_elastic_hertz",
         relative_error(hit.contact.duration(), t_c));
  report("paper_bead_wall_rel_err_duration_vs_damped_reference",
         relative_error(hit.contact.duration(), t_ref));
  report("paper_bead_wall_rel_err_restitution", relative_error(hit.rebound_ratio, mat.restitution));
  EXPECT_TRUE(near_relative("duration", hit.contact.duration(), t_ref, kPaperStepTolerance));
  EXPECT_TRUE(
      near_relative("rebound ratio", hit.rebound_ratio, mat.restitution, kPaperStepTolerance));
  EXPECT_TRUE(recorded("paper_bead_wall_duration", hit.contact.duration()));
  EXPECT_TRUE(recorded("paper_bead_wall_rebound_ratio", hit.rebound_ratio));
}

}  // namespace
}  // namespace gs::validation
