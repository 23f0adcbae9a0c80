// The sampler's lean contact count gives exactly the bead-bead numbers of the full one; an
// observed run gives the bits of a run split at the observed steps.

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "packing_fixture.hpp"

namespace gs::dem {
namespace {

/// Compares both counts at every observed step of a run.
class BothCounts final : public RunObserver {
 public:
  explicit BothCounts(BeadMask layer) : layer_(std::move(layer)) {}
  std::int64_t next_step() const override { return next_; }
  bool observe(const LiveState& live) override {
    const ContactCounts full = count_contacts(live, &layer_);
    const ContactCounts lean = count_pair_contacts(live, layer_);
    EXPECT_EQ(lean.beads, full.beads);
    EXPECT_EQ(lean.pair_contacts, full.pair_contacts);
    EXPECT_EQ(lean.pair_slipping, full.pair_slipping);
    EXPECT_EQ(lean.contact_ends, full.contact_ends);
    contacts += full.pair_contacts;
    slipping += full.pair_slipping;
    next_ += 3;
    return true;
  }
  std::int64_t contacts = 0, slipping = 0;

 private:
  BeadMask layer_;
  std::int64_t next_ = 1;
};

TEST(Observables, TheSamplersPairCountIsTheFullCountsBeadBeadPart) {
  DemState s = testing::overlapping_packing();
  BeadMask layer(s.particles.size(), 0);
  for (std::size_t k = 0; k < layer.size(); ++k)
    layer[k] = s.particles.position[k].y() > 1.5e-3 && s.particles.position[k].y() < 3.5e-3;
  Stepper stepper(s, 1);
  BothCounts counts(layer);
  stepper.run(30, nullptr, &counts);
  EXPECT_GT(counts.contacts, 0);
  EXPECT_GT(counts.slipping, 0) << "no slipping contact: the comparison misses that count";
}

/// Each bead's x, v and w, as one list of bits.
std::vector<Vec3> bead_state(const DemState& s) {
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    out.push_back(s.particles.position[k]);
    out.push_back(s.particles.velocity[k]);
    out.push_back(s.particles.angular_velocity[k]);
  }
  return out;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

/// Keeps the live beads' state at chosen steps; ends the run at the last.
class StateAt final : public RunObserver {
 public:
  explicit StateAt(std::vector<std::int64_t> steps) : steps_(std::move(steps)) {}
  std::int64_t next_step() const override { return steps_[seen.size()]; }
  bool observe(const LiveState& live) override {
    std::vector<Vec3> beads;
    for (std::size_t k = 0; k < live.size(); ++k) {
      beads.push_back(live.position(k));
      beads.push_back(live.velocity(k));
      beads.push_back(live.angular_velocity(k));
    }
    seen.push_back(std::move(beads));
    return seen.size() < steps_.size();
  }
  std::vector<std::vector<Vec3>> seen;

 private:
  std::vector<std::int64_t> steps_;
};

TEST(Observables, AnObservedRunGivesTheBitsOfARunSplitAtItsSteps) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    DemState observed = testing::overlapping_packing(), split = observed;
    Stepper a(observed, threads), b(split, threads);
    StateAt at({3, 7, 12});
    // The observer ends the run at step 12, of the 30 asked for.
    EXPECT_EQ(a.run(30, nullptr, &at), 12);
    ASSERT_EQ(at.seen.size(), 3u);
    std::int64_t done = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int64_t until = std::int64_t(k == 0 ? 3 : k == 1 ? 7 : 12);
      done += b.run(until - done);
      EXPECT_TRUE(same_bits(at.seen[k], bead_state(split))) << "observed step " << until;
    }
    EXPECT_TRUE(same_bits(bead_state(observed), bead_state(split)));
    EXPECT_EQ(observed.step, split.step);
    // The forces it leaves for the next run's first kick are the step's too.
    a.run(10);
    b.run(10);
    EXPECT_TRUE(same_bits(bead_state(observed), bead_state(split)));
  }
}

}  // namespace
}  // namespace gs::dem
