// A checkpoint says which pair kernel and build wrote it, and a process with another one does
// not resume it: the kernels may round differently, so the resumed run would have neither's bits.

#include <gtest/gtest.h>

#include <filesystem>

#include "io/hdf5/checkpoint.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/store/cache_store.hpp"
#include "tiny_workflow.hpp"

namespace gs::pipeline {
namespace {

dem::DemState one_bead() {
  dem::DemState s;
  s.box = dem::PeriodicBox(2e-3, 2e-3);
  s.walls[1].y = 2e-3;
  s.particles.add(0, 3e-4, s.material.density, Vec3(1e-3, 1e-3, 1e-3));
  return s;
}

TEST(CheckpointKernel, ACheckpointOfThisKernelResumes) {
  const CacheStore store(test::fresh_dir("checkpoint_kernel_same"));
  save_checkpoint(store, "k", one_bead(), {{"next_step", 3}}, {});
  const auto cp = load_checkpoint(store, "k", {});
  ASSERT_TRUE(cp.has_value());
  EXPECT_EQ(cp->extra.at("next_step"), 3);
  EXPECT_EQ(cp->extra.at("computed_with"), kernel_identity());
}

TEST(CheckpointKernel, ACheckpointOfAnotherKernelIsRecomputedWithAWarning) {
  const CacheStore store(test::fresh_dir("checkpoint_kernel_other"));
  save_checkpoint(store, "k", one_bead(), {{"next_step", 3}}, {});
  nlohmann::json other = kernel_identity();
  other["pair_kernel"] = "another";
  const std::string path = store.partial_dir("k") + "/" + kCheckpointFile;
  io::write_checkpoint(path, one_bead(), {{"next_step", 3}, {"computed_with", other}});
  std::string warning;
  EXPECT_FALSE(load_checkpoint(store, "k", [&](const std::string& w) { warning = w; }));
  EXPECT_NE(warning.find("another"), std::string::npos) << warning;
  EXPECT_FALSE(std::filesystem::exists(store.partial_dir("k"))) << "the stale partial stays";
}

}  // namespace
}  // namespace gs::pipeline
