// Packing generation, compaction to the target stress, relaxation ending on its criterion,
// resumption from a serialised state.

#include <gtest/gtest.h>

#include <cstring>

#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"
#include "sample_fixture.hpp"

namespace gs::protocols {
namespace {

TEST(Packing, SizeDistributionFollowsMassFraction) {
  PackingParams p = testing::small_packing(400, 11);
  const PackingResult r = generate_packing(p);
  // n_s r_s^3 / (n_s r_s^3 + n_l r_l^3) = 0.6, solved independently for n_s + n_l = 400.
  const double ratio = 0.6 / 0.4 * std::pow(4.0 / 3.0, 3);  // n_s / n_l
  const double expected_small = 400 * ratio / (1 + ratio);
  EXPECT_NEAR(double(r.report.small), expected_small, 0.51);
  EXPECT_EQ(r.report.small + r.report.large, 400);
  double mass_small = 0, mass = 0;
  for (std::size_t k = 0; k < r.state.particles.size(); ++k) {
    mass += r.state.particles.mass[k];
    if (r.state.particles.radius[k] == p.radius_small) mass_small += r.state.particles.mass[k];
  }
  EXPECT_NEAR(mass_small / mass, 0.6, 0.01);
  EXPECT_NEAR(r.report.packing_fraction, 0.3, 0.02);
}

TEST(Packing, SameSeedSamePacking) {
  const PackingResult a = generate_packing(testing::small_packing(200, 5));
  const PackingResult b = generate_packing(testing::small_packing(200, 5));
  const PackingResult c = generate_packing(testing::small_packing(200, 6));
  ASSERT_EQ(a.state.particles.size(), b.state.particles.size());
  EXPECT_EQ(0, std::memcmp(a.state.particles.position.data(), b.state.particles.position.data(),
                           a.state.particles.size() * sizeof(Vec3)));
  EXPECT_NE(0, std::memcmp(a.state.particles.position.data(), c.state.particles.position.data(),
                           a.state.particles.size() * sizeof(Vec3)));
}

TEST(Packing, TooDenseTargetIsAClearError) {
  PackingParams p = testing::small_packing(400, 1);
  p.height *= 0.5;  // packing fraction 0.6: beyond random insertion
  EXPECT_THROW(generate_packing(p), InputError);
}

TEST(Preparation, CompactionReachesStressAndRelaxationEndsOnCriterion) {
  const Real sigma = 1e5;
  PackingResult packed = generate_packing(testing::small_packing(150, 3));
  dem::DemState& s = packed.state;
  StageContext ctx;
  ctx.threads = 2;
  CompactionParams c;
  c.stress = sigma;
  c.duration = 0.05;
  c.servo.gain_p = 0.05;
  s.material.air_damping = 2e-5;
  const StageReport compaction = run_compaction(s, c, ctx);
  const dem::WallStresses w = dem::wall_stresses(s);
  EXPECT_NEAR(w.normal[1], sigma, 0.01 * sigma) << compaction.reason;
  EXPECT_NEAR(w.normal[0], sigma, 0.01 * sigma) << compaction.reason;
  EXPECT_EQ(compaction.end, StageEnd::criterion) << compaction.reason;

  RelaxationParams r;
  r.stress = sigma;
  r.duration = 0.05;
  r.servo.gain_p = 0.05;
  const StageReport relaxation = run_relaxation(s, r, ctx);
  EXPECT_EQ(relaxation.end, StageEnd::criterion) << relaxation.reason;
  EXPECT_LT(relaxation.simulated_time, r.duration);
  const SampleRecord rec = record_sample(s);
  EXPECT_NEAR(rec.stress_top, sigma, 0.01 * sigma);
  EXPECT_GT(rec.packing_fraction, 0.5);
  EXPECT_GT(rec.coordination, 3.0);
  std::cout << "compaction: " << compaction.to_json().dump()
            << "\nrelaxation: " << relaxation.to_json().dump()
            << "\nsample: " << rec.to_json().dump() << "\n";
}

TEST(Preparation, InterruptedStageResumesBitwise) {
  dem::DemState start = generate_packing(testing::small_packing(120, 9)).state;
  CompactionParams c;
  c.stress = 1e5;
  c.duration = 4e-3;
  c.criterion.enabled = false;
  c.servo.gain_p = 0.05;
  StageContext ctx;
  ctx.threads = 1;
  ctx.chunk_steps = 1000;

  dem::DemState uninterrupted = start;
  run_compaction(uninterrupted, c, ctx);

  // Stop after the first checkpoint, keep (state, cursor) as a checkpoint would, resume.
  dem::DemState interrupted = start;
  std::atomic<bool> stop{false};
  std::string cursor_json;
  dem::DemState saved;
  StageContext first = ctx;
  first.stop = &stop;
  first.checkpoint_every = 20000;
  first.checkpoint = [&](const std::string& cursor) {
    cursor_json = cursor;
    saved = interrupted;
    stop = true;
  };
  const StageReport part = run_compaction(interrupted, c, first);
  ASSERT_EQ(part.end, StageEnd::stopped);
  ASSERT_FALSE(cursor_json.empty());
  dem::DemState resumed = saved;
  run_compaction(resumed, c, ctx, StageCursor::from_json(nlohmann::json::parse(cursor_json)));
  ASSERT_EQ(resumed.step, uninterrupted.step);
  const std::size_t n = resumed.particles.size();
  EXPECT_EQ(0, std::memcmp(resumed.particles.position.data(),
                           uninterrupted.particles.position.data(), n * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(resumed.particles.velocity.data(),
                           uninterrupted.particles.velocity.data(), n * sizeof(Vec3)));
  EXPECT_EQ(resumed.walls[1].y, uninterrupted.walls[1].y);
}

}  // namespace
}  // namespace gs::protocols
