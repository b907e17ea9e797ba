// The orca planner on constructed worlds: robots swapping head-on and crossing pass
// without touching, a robot gets past a box crossing its path, and a robot squeezed
// between boxes with no permitted velocity takes the least-penetration one.
#include "algorithms/orca.hpp"

#include <gtest/gtest.h>

#include "core/episode.hpp"
#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::box_at;
using testing::make_world;

int count(const Recording& rec, CollisionKind kind) {
  int n = 0;
  for (const Collision& c : rec.collisions) n += c.kind == kind ? 1 : 0;
  return n;
}

bool all_captured(const Recording& rec) {
  for (const auto c : rec.frames.back().captured) {
    if (c == 0) return false;
  }
  return true;
}

Recording run_orca(const World& w, OrcaSettings settings = {}) {
  OrcaPlanner orca(settings);
  return run_episode(w, orca, {});
}

TEST(Orca, TwoRobotsSwappingHeadOnPassWithoutCollision) {
  const World w = make_world({{Vec2(150, 250), Vec2(350, 250)}, {Vec2(350, 250), Vec2(150, 250)}});
  const Recording rec = run_orca(w);
  EXPECT_TRUE(all_captured(rec));
  EXPECT_EQ(count(rec, CollisionKind::robot), 0);
  EXPECT_LT(rec.steps(), 30);  // 200 apart at 16 per step: 13 steps straight
  for (const auto e : rec.evaluations) EXPECT_EQ(e, 0U);
}

TEST(Orca, FourRobotsInACrossPassWithoutCollision) {
  const World w = make_world({{Vec2(150, 250), Vec2(350, 250)},
                              {Vec2(350, 250), Vec2(150, 250)},
                              {Vec2(250, 150), Vec2(250, 350)},
                              {Vec2(250, 350), Vec2(250, 150)}});
  // At a horizon long enough to see the others coming. At the tuned default (horizon 2,
  // margin 1) the four meet with no permitted velocity left and the fallback's least
  // penetration touches: 3 robot collisions (BENCHMARKS.md, "Baselines").
  OrcaSettings long_horizon;
  long_horizon.time_horizon = 5.0;
  long_horizon.margin = 0.5;
  const Recording rec = run_orca(w, long_horizon);
  EXPECT_TRUE(all_captured(rec));
  EXPECT_EQ(count(rec, CollisionKind::robot), 0);
}

TEST(Orca, ARobotGetsPastABoxCrossingItsPath) {
  // The box crosses y = 250 near x = 250 about when the robot would reach it.
  const World w = make_world({{Vec2(100, 250), Vec2(400, 250)}}, {box_at(Vec2(250, 170), 30, Vec2(0, 8))});
  const Recording rec = run_orca(w);
  EXPECT_TRUE(all_captured(rec));
  EXPECT_EQ(count(rec, CollisionKind::box_blocked) + count(rec, CollisionKind::box_swept), 0);
  // Without avoidance it would have been hit: greedy's straight line meets the box.
  bool meets = false;
  for (int t = 0; t <= 20; ++t) {
    const Vec2 robot(100 + 16 * t, 250);
    const Vec2 box(250, 170 + 8 * t);
    meets = meets || point_box_distance(robot, Box::square(box, 30)) < 5.0;
  }
  EXPECT_TRUE(meets);
}

TEST(Orca, NoPermittedVelocityFallsBackToTheLeastPenetration) {
  // Two boxes close in on the robot from left and right: every velocity in the speed
  // disc violates one of their half-planes, so the 3-D program chooses.
  Knowledge k;
  k.robots = {Vec2(250, 250)};
  k.active = {1};
  k.goals = {Vec2(400, 250)};
  k.goals_next = {Vec2(400, 250)};
  const Box left = Box::square(Vec2(226, 250), 30);
  const Box right = Box::square(Vec2(274, 250), 30);
  k.visible = {{{0, left, left.translated(Vec2(6, 0))}, {1, right, right.translated(Vec2(-6, 0))}}};
  OrcaPlanner orca(OrcaSettings{});
  const WorldConfig config;
  const std::vector<Vec2> next = orca.next_positions(k, config);
  EXPECT_EQ(orca.fallbacks(), 1);
  const Vec2 move = next[0] - k.robots[0];
  EXPECT_TRUE(move.allFinite());
  EXPECT_LE(move.norm(), config.robot_speed + 1e-9);
  // Squeezed along x, the least penetration is to leave along y, not toward the goal.
  EXPECT_GT(std::fabs(move.y()), std::fabs(move.x()));
}

}  // namespace
}  // namespace swarmbench
