// The wall passes of dem/simd/wall_kernel.hpp (scalar, AVX2, AVX-512) against evaluate_contact
// on each contact as a wall gives it (normal (0, n_y, 0), lever r - delta/2 on the bead, none on
// the wall, rolling lever r, the wall's spin zero), bit for bit: forces, torques, histories and
// slipping, on random contacts mixing sticking and slipping ones, on both walls, with counts
// that are not a multiple of the lane count.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "contact_models.hpp"
#include "core/rng.hpp"
#include "dem/contact/contact_model.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/material.hpp"
#include "dem/simd/simd_level.hpp"
#include "dem/simd/wall_kernel.hpp"

namespace gs::dem {
namespace {

bool same_bits(Real a, Real b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// One wall contact through evaluate_contact, out of line as the stepper had it before the
/// wall pass: inlined into a caller that knows more of its arguments, the compiler may fuse the
/// law's products and sums otherwise.
template <class Model>
[[gnu::noinline]] ContactResult one_wall_contact(const ContactConstants& c,
                                                 const ContactCoefficients& cc, Real dt, Real n_y,
                                                 Real overlap, Real radius, const Vec3& v_rel,
                                                 const Vec3& omega, Vec3& xi) {
  const Real lever = radius - 0.5 * overlap;
  return evaluate_contact<Model>(c, cc, dt, Vec3(0, n_y, 0), overlap, v_rel, omega, Vec3::Zero(),
                                 lever, 0.0, radius, xi);
}

template <class Model>
class WallKernel : public ::testing::Test {};

TYPED_TEST_SUITE(WallKernel, AllContactModels);

TYPED_TEST(WallKernel, GivesTheBitsOfTheOneContactLaw) {
  using Model = TypeParam;
  const ContactConstants c = make_contact_constants(Material{});
  const Real dt = 1e-7;
  for (const std::size_t count : {std::size_t(1), std::size_t(13), WallBatch::kBeads}) {
    for (int side = 0; side < 2; ++side) {
      SCOPED_TRACE(::testing::Message() << count << " contacts, side " << side);
      const Real n_y = side == 0 ? 1.0 : -1.0;
      const CounterRng rng(17 + count, std::uint64_t(side));
      std::uint64_t draw = 0;
      auto u = [&] { return rng.uniform(draw++) - 0.5; };  // in [-0.5, 0.5)
      auto input = std::make_unique<WallBatch>();
      WallBatch& in = *input;
      in.count = count;
      for (std::size_t e = 0; e < count; ++e) {
        in.bead[e] = Index(e);
        in.radius[e] = 4e-4 * (1 + 0.25 * u());
        in.overlap[e] = in.radius[e] * 1e-3 * (u() + 0.55);  // 0.05 .. 1.05 permille of r
        in.v_x[e] = 0.2 * u();
        in.v_y[e] = 0.2 * u();
        in.v_z[e] = 0.2 * u();
        // Some beads do not spin: the rolling term's zero-spin branch must be hit.
        const Real spin = e % 7 == 0 ? 0.0 : 400.0;
        in.w_x[e] = spin * u();
        in.w_y[e] = spin * u();
        in.w_z[e] = spin * u();
        const Real mass = 2500 * 4.18879 * in.radius[e] * in.radius[e] * in.radius[e];
        const ContactCoefficients cc = wall_coefficients(c, in.radius[e], mass);
        in.normal[e] = cc.normal;
        in.damping[e] = cc.damping;
        const Real size = std::pow(10.0, -8 + 3 * (u() + 0.5));  // 1e-8 .. 1e-5 m: both regimes
        in.xi_x[e] = size * u();
        in.xi_y[e] = size * u();
        in.xi_z[e] = size * u();
      }
      const WallLawArgs args{dt,         c.shear_to_normal,  c.tangential_damping_ratio,
                             c.friction, c.rolling_friction, n_y};
      int slipping = 0;
      for (const PairKernelIsa isa :
           {PairKernelIsa::scalar, PairKernelIsa::avx2, PairKernelIsa::avx512}) {
        if (!isa_available(isa)) continue;
        SCOPED_TRACE(isa_name(isa));
        auto batch = std::make_unique<WallBatch>(in);
        batch->pad();
        wall_pass_for<Model>(isa)(args, *batch);
        slipping = 0;
        for (std::size_t e = 0; e < count; ++e) {
          const ContactCoefficients cc{in.radius[e], in.normal[e], in.damping[e], 0.0};
          Vec3 xi(in.xi_x[e], in.xi_y[e], in.xi_z[e]);
          const ContactResult r = one_wall_contact<Model>(
              c, cc, dt, n_y, in.overlap[e], in.radius[e], Vec3(in.v_x[e], in.v_y[e], in.v_z[e]),
              Vec3(in.w_x[e], in.w_y[e], in.w_z[e]), xi);
          const Real got[9] = {batch->force_x[e],  batch->force_y[e],  batch->force_z[e],
                               batch->torque_x[e], batch->torque_y[e], batch->torque_z[e],
                               batch->xi_x[e],     batch->xi_y[e],     batch->xi_z[e]};
          const Real want[9] = {r.force.x(),    r.force.y(),    r.force.z(),
                                r.torque_i.x(), r.torque_i.y(), r.torque_i.z(),
                                xi.x(),         xi.y(),         xi.z()};
          for (int q = 0; q < 9; ++q)
            ASSERT_TRUE(same_bits(got[q], want[q]))
                << "contact " << e << ", value " << q << ": " << got[q] << " vs " << want[q];
          ASSERT_EQ(batch->slipping[e] != 0, r.status == ContactStatus::slipping) << e;
          slipping += batch->slipping[e];
        }
      }
      // The draw must reach both regimes where friction is on.
      if (Model::has_friction && count >= 13) {
        EXPECT_GT(slipping, 0);
        EXPECT_LT(slipping, int(count));
      }
    }
  }
}

}  // namespace
}  // namespace gs::dem
