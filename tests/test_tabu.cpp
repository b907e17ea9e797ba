#include "core/tabu.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

TEST(LocalTabu, HoldsObservedAndPredictedRegionsPerRobot) {
  Knowledge k;
  k.visible.resize(2);
  const Box now = Box::square(Vec2(10, 10), 4);
  k.visible[1].push_back({3, now, now.translated(Vec2(1, 0))});
  const auto lists = build_local_tabu(k);
  ASSERT_EQ(lists.size(), 2U);
  EXPECT_TRUE(lists[0].regions.empty());
  ASSERT_EQ(lists[1].regions.size(), 2U);
  EXPECT_EQ(lists[1].regions[0].lo, now.lo);
  EXPECT_EQ(lists[1].regions[1].lo, now.lo + Vec2(1, 0));
}

TEST(GlobalTabu, KeepsTheLastLPositions) {
  GlobalTabuList g(2, 3);
  for (int t = 0; t < 5; ++t) g.visit(0, Vec2(t, 0));
  const auto v = g.visited(0);
  ASSERT_EQ(v.size(), 3U);
  EXPECT_EQ(v[0], Vec2(2, 0));
  EXPECT_EQ(v[2], Vec2(4, 0));
  EXPECT_TRUE(g.visited(1).empty());
}

TEST(GlobalTabu, MemoryZeroRemembersNothing) {
  GlobalTabuList g(1, 0);
  g.visit(0, Vec2(1, 1));
  EXPECT_TRUE(g.visited(0).empty());
  EXPECT_THROW(GlobalTabuList(1, -1), Error);
}

}  // namespace
}  // namespace swarmbench
