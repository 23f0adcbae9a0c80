// LayoutCache: a kept lay-out comes back for its runs, once, with its halo plan; beyond its
// capacity the least recently used one is forgotten.

#include "dem/layout_cache.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace gs::dem {
namespace {

RunsLayout layout_for(std::size_t boundary, std::uint64_t last_use) {
  RunsLayout l;
  l.j.split = {0, boundary, 40};
  l.j.records = 1000 + boundary;
  l.halo_planned = boundary % 2 == 0;
  l.halo.ghosts = 10 * boundary;
  l.last_use = last_use;
  return l;
}

TEST(LayoutCache, GivesBackTheLayoutOfItsRunsOnce) {
  LayoutCache cache;
  cache.keep(layout_for(19, 1));
  cache.keep(layout_for(20, 2));
  EXPECT_FALSE(cache.take({0, 21, 40}).has_value());
  EXPECT_FALSE(cache.take({0, 20}).has_value());
  const auto taken = cache.take({0, 20, 40});
  ASSERT_TRUE(taken.has_value());
  EXPECT_EQ(taken->j.records, 1020u);
  EXPECT_TRUE(taken->halo_planned);
  EXPECT_EQ(taken->halo.ghosts, 200u);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_FALSE(cache.take({0, 20, 40}).has_value());
  EXPECT_TRUE(cache.take({0, 19, 40}).has_value());
  EXPECT_EQ(cache.size(), 0u);
}

TEST(LayoutCache, ForgetsTheLeastRecentlyUsedBeyondItsCapacity) {
  LayoutCache cache;
  // Kept out of the order of their use: the one used first goes.
  const std::vector<std::uint64_t> uses = {5, 2, 7, 9, 4};
  for (std::size_t k = 0; k < uses.size(); ++k) cache.keep(layout_for(10 + k, uses[k]));
  EXPECT_EQ(cache.size(), LayoutCache::kCapacity);
  EXPECT_FALSE(cache.take({0, 11, 40}).has_value());
  for (std::size_t boundary : {10u, 12u, 13u, 14u})
    EXPECT_TRUE(cache.take({0, boundary, 40}).has_value()) << boundary;
  cache.keep(layout_for(30, 1));
  cache.clear();
  EXPECT_EQ(cache.size(), 0u);
}

}  // namespace
}  // namespace gs::dem
