#include "core/perception.hpp"

#include <gtest/gtest.h>

#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::box_at;
using testing::make_world;

TEST(Perception, FirstSightingIsAssumedStatic) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(150, 100), 20, Vec2(3, 4))});
  Perception p;
  const Knowledge k = p.observe(w);
  ASSERT_EQ(k.visible[0].size(), 1U);
  EXPECT_EQ(k.visible[0][0].now.center(), Vec2(150, 100));
  EXPECT_EQ(k.visible[0][0].next.center(), Vec2(150, 100));
}

TEST(Perception, SecondSightingPredictsByEquationsOneAndTwo) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(150, 100), 20, Vec2(3, 4))});
  Perception p;
  p.observe(w);
  const Vec2 stay[] = {Vec2(100, 100)};
  w.advance(stay);
  const Knowledge k = p.observe(w);
  ASSERT_EQ(k.visible[0].size(), 1U);
  // Displacement (3, 4) over one step: speed 5 along atan2(4, 3).
  EXPECT_EQ(k.visible[0][0].now.center(), Vec2(153, 104));
  EXPECT_EQ(k.visible[0][0].next.center(), Vec2(156, 108));
  EXPECT_EQ(k.visible[0][0].next.hi - k.visible[0][0].next.lo, Vec2(20, 20));
}

TEST(Perception, OnlyBoxesWithinSensingRangeAreSeen) {
  // Box boundary 80 from the robot (R_s) is seen; 81 is not.
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}},
                       {box_at(Vec2(190, 100), 20), box_at(Vec2(100, 191), 20)});
  Perception p;
  const Knowledge k = p.observe(w);
  ASSERT_EQ(k.visible[0].size(), 1U);
  EXPECT_EQ(k.visible[0][0].index, 0);
}

TEST(Perception, BoxLostFromViewIsStaticAgainWhenReacquired) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(178, 100), 20, Vec2(4, 0))});
  Perception p;
  EXPECT_EQ(p.observe(w).visible[0].size(), 1U);  // boundary at 68
  const Vec2 stay[] = {Vec2(100, 100)};
  for (int t = 0; t < 4; ++t) w.advance(stay);  // boundary at 84: out of range
  EXPECT_TRUE(p.observe(w).visible[0].empty());
  World back = w;
  const Vec2 closer[] = {Vec2(110, 100)};
  back.advance(closer);
  const Knowledge k = p.observe(back);
  ASSERT_EQ(k.visible[0].size(), 1U);
  EXPECT_EQ(k.visible[0][0].next.center(), k.visible[0][0].now.center());
}

TEST(Perception, GoalsArePredictedFromTheirLastTwoPositions) {
  World w = make_world({{Vec2(100, 100), Vec2(300, 400), Vec2(2, -1)}});
  Perception p;
  Knowledge k = p.observe(w);
  EXPECT_EQ(k.goals_next[0], Vec2(300, 400));  // first sighting: static
  const Vec2 stay[] = {Vec2(100, 100)};
  w.advance(stay);
  k = p.observe(w);
  EXPECT_EQ(k.goals[0], Vec2(302, 399));
  EXPECT_EQ(k.goals_next[0], Vec2(304, 398));
}

TEST(Perception, PredictionDoesNotReadTheTrueFuture) {
  // The goal reflects off the wall at the next step; the prediction cannot know.
  World w = make_world({{Vec2(100, 100), Vec2(300, 494), Vec2(0, 4)}});
  Perception p;
  p.observe(w);
  const Vec2 stay[] = {Vec2(100, 100)};
  w.advance(stay);  // 498
  const Knowledge k = p.observe(w);
  EXPECT_EQ(k.goals_next[0], Vec2(300, 502));  // straight on, through the wall
  const Knowledge o = Perception::observe_oracle(w);
  EXPECT_EQ(o.goals_next[0], Vec2(300, 498));  // the true next position: 502 -> 498
}

}  // namespace
}  // namespace swarmbench
