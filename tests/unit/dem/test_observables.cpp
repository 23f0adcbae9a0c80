// The sampler's lean contact count gives exactly the bead-bead numbers of the full one.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gs::dem
