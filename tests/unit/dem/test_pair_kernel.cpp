// The pair passes of dem/simd/pair_kernel.hpp (scalar, AVX2, AVX-512) against the scalar contact
// law evaluate_contact applied candidate by candidate, on random contacts that mix open, sticking
// and slipping ones, with a candidate count that is not a multiple of the lane count; and the
// AVX-512 pass against the AVX2 one bit for bit (what lets the stepper pick either).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "contact_models.hpp"
#include "core/rng.hpp"
#include "dem/contact/contact_model.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/material.hpp"
#include "dem/neighbor/contact_candidates.hpp"
#include "dem/simd/pair_kernel.hpp"
#include "dem/simd/pair_kernel_avx512.hpp"
#include "dem/simd/simd_level.hpp"

namespace gs::dem {
namespace {

struct Scene {
  std::vector<Vec3> position, velocity, spin;
  std::vector<Real> radius, mass;
  CandidateLanes lanes;
  std::size_t count = 0;  // real candidates; lanes.padded_size() is the next whole lane group
};

// Each candidate has its own two beads, at a distance drawn around contact (about a third open)
// and through a periodic image offset, with a random history whose size spans sticking and
// slipping. radius_kinds > 0: the radii take that many values, so the constants take few.
Scene make_scene(const ContactConstants& c, std::size_t candidates, std::uint64_t seed,
                 std::size_t radius_kinds = 0) {
  Scene s;
  const CounterRng rng(seed, 0);
  std::uint64_t draw = 0;
  auto u = [&] { return rng.uniform(draw++) - 0.5; };  // in [-0.5, 0.5)
  const std::size_t beads = 2 * candidates;
  for (std::size_t k = 0; k < beads; ++k) {
    const Real spread = u();
    s.radius.push_back(radius_kinds == 0
                           ? 1.5e-4 * (1 + 0.4 * spread)
                           : 1.5e-4 * (1 + 0.4 * Real(k % radius_kinds) / Real(radius_kinds)));
    s.mass.push_back(2500 * 4.18879 * std::pow(s.radius.back(), 3));
    s.position.push_back(Vec3(u(), u(), u()) * 1e-3);
    s.velocity.push_back(Vec3(u(), u(), u()) * 0.2);
    // Some beads do not spin: the rolling term's zero-spin branch must be hit.
    s.spin.push_back(k % 7 == 0 ? Vec3(Vec3::Zero()) : Vec3(Vec3(u(), u(), u()) * 400.0));
  }
  s.count = candidates;
  CandidateLanes& l = s.lanes;
  l.assign_zero(candidates);
  const std::size_t padded = l.padded_size();
  // Records in reverse candidate order (the stepper uses j's order): the pass must scatter.
  l.j_slot.resize(padded);
  for (std::size_t t = 0; t < padded; ++t)
    l.j_slot[t] = Index(t < candidates ? candidates - 1 - t : t);
  const Real lx = 2e-3, lz = 3e-3;
  l.box_x = lx;
  l.box_z = lz;
  for (std::size_t t = 0; t < candidates; ++t) {
    const Index i = Index(2 * t), j = Index(2 * t + 1);
    const std::int8_t image_x = t % 3 == 0 ? 1 : 0, image_z = t % 5 == 0 ? -1 : 0;
    const Real ox = image_x * lx, oz = image_z * lz;
    const Vec3 dir = Vec3(u(), u(), u()).normalized();
    // Negative: overlap up to 3 um; positive: open. Overlaps below 0.1 um are avoided: there a
    // rounding of |d| (about 1e-16 (r_i + r_j)) alone moves the force by more than 1e-12
    // relative, whichever way either pass rounds.
    Real gap = (u() + 0.25) * 4e-6;
    if (std::abs(gap) < 1e-7) gap = std::copysign(1e-7, gap) + gap;
    const Real dist = s.radius[i] + s.radius[j] + gap;
    s.position[j] = s.position[i] - dist * dir + Vec3(ox, 0, oz);
    const ContactCoefficients cc =
        pair_coefficients(c, s.radius[i], s.radius[j], s.mass[i], s.mass[j]);
    l.i[t] = i;
    l.j[t] = j;
    l.image_x[t] = image_x;
    l.image_z[t] = image_z;
    l.radius_sum[t] = cc.radius_sum;
    l.normal[t] = cc.normal;
    l.damping[t] = cc.damping;
    l.rolling_lever[t] = cc.rolling_lever;
    const Real size = std::pow(10.0, -8 + 3 * (u() + 0.5));  // 1e-8 .. 1e-5 m
    l.xi_x[t] = size * u();
    l.xi_y[t] = size * u();
    l.xi_z[t] = size * u();
    l.status[t] = ContactStatus::sticking;
  }
  return s;
}

std::vector<PairBead> pack(const Scene& s) {
  std::vector<PairBead> beads(s.radius.size());
  for (std::size_t k = 0; k < beads.size(); ++k)
    pack_pair_bead(beads[k], s.position[k], s.velocity[k], s.spin[k], s.radius[k]);
  return beads;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool close(Real a, Real b, Real scale) {
  return std::abs(a - b) <= 1e-12 * scale;
}

template <class Model>
class PairKernel : public ::testing::Test {};

TYPED_TEST_SUITE(PairKernel, AllContactModels);

TYPED_TEST(PairKernel, MatchesTheScalarContactLaw) {
  using Model = TypeParam;
  const ContactConstants c = make_contact_constants(Material{});
  const Real dt = 1e-7;
  const std::size_t candidates = 403;  // 50 full groups of 8 and a tail of 3
  const Scene scene = make_scene(c, candidates, 17);
  const std::vector<PairBead> beads = pack(scene);

  // Reference: evaluate_contact per candidate, with the geometry written out here.
  std::vector<Vec3> force(candidates), torque_i(candidates), torque_j(candidates), xi(candidates);
  std::vector<ContactStatus> status(candidates);
  std::size_t open = 0, sticking = 0, slipping = 0;
  for (std::size_t t = 0; t < candidates; ++t) {
    const CandidateLanes& l = scene.lanes;
    const Index i = l.i[t], j = l.j[t];
    const Vec3 d = scene.position[i] - scene.position[j] + Vec3(l.offset_x(t), 0, l.offset_z(t));
    xi[t] = Vec3(l.xi_x[t], l.xi_y[t], l.xi_z[t]);
    if (d.norm() >= l.radius_sum[t]) {
      force[t] = torque_i[t] = torque_j[t] = Vec3::Zero();
      if (Model::has_friction) xi[t].setZero();
      status[t] = ContactStatus::open;
      ++open;
      continue;
    }
    const Real overlap = l.radius_sum[t] - d.norm();
    const ContactCoefficients cc{l.radius_sum[t], l.normal[t], l.damping[t], l.rolling_lever[t]};
    const ContactResult r = evaluate_contact<Model>(
        c, cc, dt, d / d.norm(), overlap, scene.velocity[i] - scene.velocity[j], scene.spin[i],
        scene.spin[j], scene.radius[i] - overlap / 2, scene.radius[j] - overlap / 2,
        cc.rolling_lever, xi[t]);
    force[t] = r.force;
    torque_i[t] = r.torque_i;
    torque_j[t] = r.torque_j;
    status[t] = r.status;
    ++(r.status == ContactStatus::slipping ? slipping : sticking);
  }
  EXPECT_GT(open, 20u);
  EXPECT_GT(sticking, 20u);
  if (Model::has_friction) {
    EXPECT_GT(slipping, 20u);
  }

  auto check = [&](const char* name, PairPass pass) {
    SCOPED_TRACE(name);
    CandidateLanes l = scene.lanes;
    // Padding lanes start with garbage results to show that the pass overwrites them.
    for (std::size_t t = candidates; t < l.padded_size(); ++t)
      l.i_side[t].force[0] = l.j_side[l.j_slot[t]].force[0] = l.j_side[l.j_slot[t]].torque[2] = 1.0;
    // Overlaps here are below 3 um, far under 0.5 of a radius: no fault.
    EXPECT_FALSE(pass(pair_kernel_args(c, dt, 0.5, beads.data(), l), 0, l.padded_size()));
    for (std::size_t t = 0; t < candidates; ++t) {
      SCOPED_TRACE(t);
      const Real f_scale = std::max(force[t].norm(), 1e-300);
      const Real t_scale = std::max(torque_i[t].norm() + torque_j[t].norm(), 1e-300);
      const Real xi_scale = std::max(xi[t].norm(), 1e-300);
      EXPECT_EQ(l.status[t], status[t]);
      EXPECT_TRUE(close(l.i_side[t].force[0], force[t].x(), f_scale));
      EXPECT_TRUE(close(l.i_side[t].force[1], force[t].y(), f_scale));
      EXPECT_TRUE(close(l.i_side[t].force[2], force[t].z(), f_scale));
      EXPECT_TRUE(close(l.i_side[t].torque[0], torque_i[t].x(), t_scale));
      EXPECT_TRUE(close(l.i_side[t].torque[1], torque_i[t].y(), t_scale));
      EXPECT_TRUE(close(l.i_side[t].torque[2], torque_i[t].z(), t_scale));
      // Stored negated: j subtracts it.
      for (int a = 0; a < 3; ++a) {
        EXPECT_TRUE(close(l.j_side[l.j_slot[t]].torque[a], -torque_j[t][a], t_scale));
        EXPECT_EQ(l.j_side[l.j_slot[t]].force[a], l.i_side[t].force[a]);
      }
      EXPECT_TRUE(close(l.xi_x[t], xi[t].x(), xi_scale));
      EXPECT_TRUE(close(l.xi_y[t], xi[t].y(), xi_scale));
      EXPECT_TRUE(close(l.xi_z[t], xi[t].z(), xi_scale));
    }
    for (std::size_t t = candidates; t < l.padded_size(); ++t) {
      EXPECT_EQ(l.status[t], ContactStatus::open);
      EXPECT_EQ(l.i_side[t].force[0], 0.0);
      for (int a = 0; a < 3; ++a) EXPECT_EQ(l.j_side[l.j_slot[t]].force[a], 0.0);
      for (int a = 0; a < 3; ++a) EXPECT_EQ(l.j_side[l.j_slot[t]].torque[a], 0.0);
    }
    // A pass over a part of the list gives the same bits: results depend on nothing but the
    // candidate (here: the second half again, starting at a lane-aligned split).
    CandidateLanes again = scene.lanes;
    pass(pair_kernel_args(c, dt, 0.5, beads.data(), again), 200, again.padded_size());
    for (std::size_t t = 200; t < candidates; ++t) {
      EXPECT_EQ(again.i_side[t].force[0], l.i_side[t].force[0]);
      EXPECT_EQ(again.j_side[l.j_slot[t]].torque[2], l.j_side[l.j_slot[t]].torque[2]);
      EXPECT_EQ(again.xi_y[t], l.xi_y[t]);
    }
  };
  check("scalar", &pair_range_scalar<Model>);
#ifdef __AVX2__
  check("avx2", &pair_range_avx2<Model>);
#endif
  if (isa_available(PairKernelIsa::avx512)) check("avx512", &pair_range_avx512<Model>);
}

// Constants read through the table of pair kinds give the bits of the same constants read per
// candidate, in every pass.
TYPED_TEST(PairKernel, CodedConstantsGiveTheBitsOfPerCandidateOnes) {
  using Model = TypeParam;
  const ContactConstants c = make_contact_constants(Material{});
  Scene scene = make_scene(c, 1003, 41, 3);
  code_pair_constants(scene.lanes, scene.count);
  ASSERT_TRUE(scene.lanes.coded);
  EXPECT_GT(*std::max_element(scene.lanes.pair_code.begin(), scene.lanes.pair_code.end()), 2);
  const std::vector<PairBead> beads = pack(scene);
  for (PairKernelIsa isa : {PairKernelIsa::scalar, PairKernelIsa::avx2, PairKernelIsa::avx512}) {
    if (!isa_available(isa)) continue;
    SCOPED_TRACE(isa_name(isa));
    CandidateLanes coded = scene.lanes, per_candidate = scene.lanes;
    const PairKernelArgs coded_args = pair_kernel_args(c, 1e-7, 0.5, beads.data(), coded);
    PairKernelArgs per_candidate_args = pair_kernel_args(c, 1e-7, 0.5, beads.data(), per_candidate);
    ASSERT_NE(coded_args.pair_code, nullptr);
    per_candidate_args.pair_code = nullptr;
    pair_pass_for<Model>(isa, true)(coded_args, 0, coded.padded_size());
    pair_pass_for<Model>(isa, false)(per_candidate_args, 0, per_candidate.padded_size());
    EXPECT_TRUE(same_bytes(coded.xi_x, per_candidate.xi_x));
    EXPECT_TRUE(same_bytes(coded.xi_y, per_candidate.xi_y));
    EXPECT_TRUE(same_bytes(coded.xi_z, per_candidate.xi_z));
    EXPECT_TRUE(same_bytes(coded.status, per_candidate.status));
    EXPECT_TRUE(same_bytes(coded.i_side, per_candidate.i_side));
    EXPECT_TRUE(same_bytes(coded.j_side, per_candidate.j_side));
  }
}

// Codes in order of first appearance, the padding's 0 kept, and no table once the constants
// take more values than it has entries.
TEST(PairTable, CodesUpToSevenKindsAndNoMore) {
  for (std::size_t kinds : {1, 7, 8}) {
    SCOPED_TRACE(kinds);
    CandidateLanes l;
    const std::size_t candidates = 45;
    l.assign_zero(candidates);
    for (std::size_t t = 0; t < candidates; ++t) {
      const std::size_t kind = (t * 5) % kinds;
      l.radius_sum[t] = 1e-4 * Real(1 + kind);
      l.normal[t] = 2e6;
      l.damping[t] = -3.0 * Real(1 + kind % 2);
      l.rolling_lever[t] = 5e-5;
    }
    code_pair_constants(l, candidates);
    EXPECT_EQ(l.coded, kinds < PairTable::kEntries);
    for (std::size_t t = candidates; t < l.padded_size(); ++t) EXPECT_EQ(l.pair_code[t], 0);
    if (!l.coded) {
      for (std::uint8_t code : l.pair_code) EXPECT_EQ(code, 0);
      continue;
    }
    std::size_t seen = 0;
    for (std::size_t t = 0; t < candidates; ++t) {
      const std::size_t code = l.pair_code[t];
      ASSERT_GE(code, 1u);
      ASSERT_LE(code, seen + 1);  // a new kind takes the next code
      seen = std::max(seen, code);
      EXPECT_EQ(l.pair_table.radius_sum[code], l.radius_sum[t]);
      EXPECT_EQ(l.pair_table.normal[code], l.normal[t]);
      EXPECT_EQ(l.pair_table.damping[code], l.damping[t]);
      EXPECT_EQ(l.pair_table.rolling_lever[code], l.rolling_lever[t]);
    }
    EXPECT_EQ(seen, kinds);
    EXPECT_EQ(l.pair_table.radius_sum[0], 0.0);  // the padding never touches
  }
}

#ifdef __AVX2__
// Every output of `wide` equals that of the AVX2 pass bit for bit (compared as bytes), on a
// scene large enough to mix all-open, mixed and all-touching lane groups of every width.
template <class Model>
void expect_bits_of_avx2(PairPass wide_pass) {
  const ContactConstants c = make_contact_constants(Material{});
  const Scene scene = make_scene(c, 2001, 29);
  const std::vector<PairBead> beads = pack(scene);
  CandidateLanes wide = scene.lanes, narrow = scene.lanes;
  // Zero limit: every touching candidate is a fault, so both must report one.
  EXPECT_TRUE(wide_pass(pair_kernel_args(c, 1e-7, 0.0, beads.data(), wide), 0, wide.padded_size()));
  EXPECT_TRUE(pair_range_avx2<Model>(pair_kernel_args(c, 1e-7, 0.0, beads.data(), narrow), 0,
                                     narrow.padded_size()));
  EXPECT_TRUE(same_bytes(wide.xi_x, narrow.xi_x));
  EXPECT_TRUE(same_bytes(wide.xi_y, narrow.xi_y));
  EXPECT_TRUE(same_bytes(wide.xi_z, narrow.xi_z));
  EXPECT_EQ(wide.status, narrow.status);
  for (std::size_t t = 0; t < wide.padded_size(); ++t) {
    for (auto side : {&CandidateLanes::i_side, &CandidateLanes::j_side}) {
      const SideResult &a = (wide.*side)[t], &b = (narrow.*side)[t];
      EXPECT_EQ(std::memcmp(a.force, b.force, sizeof a.force), 0) << t;
      EXPECT_EQ(std::memcmp(a.torque, b.torque, sizeof a.torque), 0) << t;
    }
  }
}

TYPED_TEST(PairKernel, Avx512GivesTheBitsOfAvx2) {
  if (!isa_available(PairKernelIsa::avx512)) GTEST_SKIP() << "no AVX-512 on this CPU or build";
  expect_bits_of_avx2<TypeParam>(&pair_range_avx512<TypeParam>);
}

// The scalar pass is the same source at width 1: a cache filled without AVX2 holds the bits of
// one filled with it (in one build: another compiler or flags may contract differently).
TYPED_TEST(PairKernel, ScalarGivesTheBitsOfAvx2) {
  expect_bits_of_avx2<TypeParam>(&pair_range_scalar<TypeParam>);
}
#endif

TEST(PairKernelFault, FlagsAnOverlapAboveTheLimit) {
  const ContactConstants c = make_contact_constants(Material{});
  const Scene scene = make_scene(c, 9, 3);
  const std::vector<PairBead> beads = pack(scene);
  using Model = ContactModel<true, true, true>;
  for (PairKernelIsa isa : {PairKernelIsa::scalar, PairKernelIsa::avx2, PairKernelIsa::avx512}) {
    if (!isa_available(isa)) continue;
    SCOPED_TRACE(isa_name(isa));
    const PairPass pass = pair_pass_for<Model>(isa);
    CandidateLanes l = scene.lanes;
    // A limit of zero: any touching candidate is a fault (the scene has touching ones).
    EXPECT_TRUE(pass(pair_kernel_args(c, 1e-7, 0.0, beads.data(), l), 0, l.padded_size()));
    l = scene.lanes;
    EXPECT_FALSE(pass(pair_kernel_args(c, 1e-7, 0.5, beads.data(), l), 0, l.padded_size()));
  }
}

}  // namespace
}  // namespace gs::dem
