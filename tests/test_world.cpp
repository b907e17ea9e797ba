#include "core/world.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::box_at;
using testing::make_world;

TEST(World, BoxesAndGoalsReflectOffTheWalls) {
  World w = make_world({{Vec2(100, 100), Vec2(300, 495), Vec2(0, 4)}},
                       {box_at(Vec2(485, 250), 20, Vec2(8, 0))});
  const Vec2 stay[] = {Vec2(100, 100)};
  w.advance(stay);
  // Box centre is kept in [10, 490]: 493 -> 487, heading back.
  EXPECT_EQ(w.state().boxes[0].center, Vec2(487, 250));
  EXPECT_EQ(w.state().boxes[0].velocity, Vec2(-8, 0));
  // Goal in [0, 500]: 499 after one step, then 503 -> 497.
  EXPECT_EQ(w.state().goals[0].position, Vec2(300, 499));
  w.advance(stay);
  EXPECT_EQ(w.state().goals[0].position, Vec2(300, 497));
  EXPECT_EQ(w.state().goals[0].velocity, Vec2(0, -4));
}

TEST(World, CaptureStopsRobotAndGoal) {
  World w = make_world({{Vec2(100, 100), Vec2(120, 100), Vec2(1, 0)},
                        {Vec2(300, 300), Vec2(300, 100)}});
  const Vec2 move[] = {Vec2(116, 100), Vec2(300, 284)};
  w.advance(move);  // goal 0 at 121: 5 from the robot = r, captured
  EXPECT_EQ(w.state().captured[0], 1);
  EXPECT_EQ(w.state().captured[1], 0);
  EXPECT_EQ(w.active_count(), 1);
  const Vec2 again[] = {Vec2(200, 200), Vec2(300, 268)};
  w.advance(again);
  EXPECT_EQ(w.state().robots[0], Vec2(116, 100));        // a captured robot stays put
  EXPECT_EQ(w.state().goals[0].position, Vec2(121, 100));  // and so does its goal
  EXPECT_FALSE(w.finished());
}

TEST(World, EpisodeEndsAtTheHorizon) {
  WorldConfig c;
  c.horizon = 3;
  World w = make_world({{Vec2(100, 100), Vec2(400, 400)}}, {}, c);
  const Vec2 stay[] = {Vec2(100, 100)};
  for (int t = 0; t < 3; ++t) {
    EXPECT_FALSE(w.finished());
    w.advance(stay);
  }
  EXPECT_TRUE(w.finished());
  EXPECT_EQ(w.state().t, 3);
}

TEST(World, MoveThroughABoxIsBlockedAndCounted) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(120, 100), 10)});
  const Vec2 through[] = {Vec2(116, 100)};
  const auto c = w.advance(through);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_TRUE(c[0].blocked);
  EXPECT_EQ(c[0].step, 1);
  EXPECT_EQ(w.state().robots[0], Vec2(100, 100));
}

TEST(World, BlockingFollowsTheMovingBox) {
  // Box face at y = 110; a segment along y = 104 is 6 > r away: free.
  World free_world = make_world({{Vec2(100, 104), Vec2(400, 104)}}, {box_at(Vec2(120, 120), 20)});
  const Vec2 pass[] = {Vec2(116, 104)};
  EXPECT_TRUE(free_world.advance(pass).empty());
  EXPECT_EQ(free_world.state().robots[0], Vec2(116, 104));
  // Same box moving down by 2: at t+1 the face is at y = 108, 4 < r away: blocked.
  World moving = make_world({{Vec2(100, 104), Vec2(400, 104)}},
                            {box_at(Vec2(120, 120), 20, Vec2(0, -2))});
  const auto c = moving.advance(pass);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(moving.state().robots[0], Vec2(100, 104));
}

TEST(World, BoxSweepingOverARobotCountsACollision) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 400)}}, {box_at(Vec2(100, 120), 20, Vec2(0, -8))});
  const Vec2 stay[] = {Vec2(100, 100)};
  const auto c = w.advance(stay);  // face moves from 110 to 102: within r
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_swept);
  EXPECT_FALSE(c[0].blocked);
}

TEST(World, ABoxCrossingThePathWithBothEndsClearBlocksTheMove) {
  // The robot goes (100,100) -> (116,100); a box of side 10 drops from y = 120 to 80
  // across x = 108 in the same step. Both ends are 15 clear; the paths cross.
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(108, 120), 10, Vec2(0, -40))});
  const Vec2 move[] = {Vec2(116, 100)};
  const auto c = w.advance(move);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_TRUE(c[0].blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(100, 100));
  // Where it stays, the box passed it at x = 108: 3 clear of its path, so no second event.
}

TEST(World, ABoxPassingOverAStandingRobotIsOneSweptCollision) {
  // The box goes from 25 above the robot to 25 below it within one step.
  World w = make_world({{Vec2(100, 100), Vec2(400, 400)}}, {box_at(Vec2(100, 130), 10, Vec2(0, -60))});
  const Vec2 stay[] = {Vec2(100, 100)};
  const auto c = w.advance(stay);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_swept);
  EXPECT_FALSE(c[0].blocked);
  EXPECT_EQ(c[0].other, 0);
}

TEST(World, ABlockedMoveIsOneCollisionEvenWhenTheBoxAlsoReachesTheRobot) {
  // Robot and box head at each other: the move is blocked, and the box ends 3 from the
  // robot where it stays. One event, one collision.
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(130, 100), 10, Vec2(-22, 0))});
  const Vec2 move[] = {Vec2(116, 100)};
  const auto c = w.advance(move);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(100, 100));
}

TEST(World, AMoveThroughAWallIsBlocked) {
  World w = make_world({{Vec2(7, 100), Vec2(400, 100)}});
  const Vec2 out[] = {Vec2(-5, 100)};
  const auto c = w.advance(out);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::wall);
  EXPECT_EQ(c[0].other, -1);
  EXPECT_TRUE(c[0].blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(7, 100));
  const Vec2 edge[] = {Vec2(4.5, 100)};  // the disc would cross the wall: blocked too
  EXPECT_EQ(w.advance(edge).size(), 1U);
  const Vec2 inside[] = {Vec2(5, 100)};  // touching is allowed
  EXPECT_TRUE(w.advance(inside).empty());
  EXPECT_EQ(w.state().robots[0], Vec2(5, 100));
}

TEST(World, RobotsSwappingPlacesAreAConflict) {
  // End positions are 16 apart, but the paths pass through each other.
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}, {Vec2(116, 100), Vec2(10, 100)}});
  const Vec2 swap[] = {Vec2(116, 100), Vec2(100, 100)};
  const auto c = w.advance(swap);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::robot);
  EXPECT_EQ(w.state().robots[0], Vec2(100, 100));
  EXPECT_EQ(w.state().robots[1], Vec2(116, 100));
  // Passing side by side, 12 apart all along: no conflict.
  World side = make_world({{Vec2(100, 100), Vec2(400, 100)}, {Vec2(116, 112), Vec2(10, 112)}});
  const Vec2 pass[] = {Vec2(116, 100), Vec2(100, 112)};
  EXPECT_TRUE(side.advance(pass).empty());
}

TEST(World, RobotInsideABoxMayLeaveIt) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(100, 100), 20)});
  const Vec2 out[] = {Vec2(116, 100)};
  const auto c = w.advance(out);
  EXPECT_TRUE(c.empty());  // ends 6 from the face: no longer in contact
  EXPECT_EQ(w.state().robots[0], Vec2(116, 100));
}

TEST(World, RobotInsideABoxCannotGoDeeper) {
  // Nearest face x = 110, 5 away; heading left goes deeper before it comes out.
  World w = make_world({{Vec2(105, 100), Vec2(10, 100)}}, {box_at(Vec2(100, 100), 20)});
  const Vec2 across[] = {Vec2(89, 100)};
  const auto c = w.advance(across);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(105, 100));
}

TEST(World, RobotTouchingABoxCannotCrossIt) {
  // The box spans x in [109, 115]; the robot, 4 from its face, would end 6 clear beyond
  // it. Passing through is blocked and counted.
  World w = make_world({{Vec2(105, 100), Vec2(400, 100)}}, {box_at(Vec2(112, 100), 6)});
  const Vec2 through[] = {Vec2(121, 100)};
  const auto c = w.advance(through);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(c[0].other, 0);
  EXPECT_TRUE(c[0].blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(105, 100));
}

TEST(World, RobotTouchingABoxCanBackAwayOrSlideAlong) {
  World back = make_world({{Vec2(106, 100), Vec2(10, 100)}}, {box_at(Vec2(120, 100), 20)});
  const Vec2 away[] = {Vec2(90, 100)};
  EXPECT_TRUE(back.advance(away).empty());  // ends clear: the contact was counted when it began
  EXPECT_EQ(back.state().robots[0], Vec2(90, 100));
  // Along the face x = 110, 4 from it all the way: not deeper, so allowed; it ends
  // within r of the face, so the contact goes on and counts.
  World slide = make_world({{Vec2(106, 108), Vec2(106, 10)}}, {box_at(Vec2(120, 100), 20)});
  const Vec2 along[] = {Vec2(106, 92)};
  const auto c = slide.advance(along);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_swept);
  EXPECT_EQ(slide.state().robots[0], Vec2(106, 92));
}

TEST(World, RobotTouchingABoxThatComesAtItFasterThanItLeavesIsBlocked) {
  // Backing away at 4 from a box closing at 8 still goes deeper relative to the box.
  World w = make_world({{Vec2(106, 100), Vec2(10, 100)}}, {box_at(Vec2(120, 100), 20, Vec2(-8, 0))});
  const Vec2 slow[] = {Vec2(102, 100)};
  const auto c = w.advance(slow);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(106, 100));
}

TEST(World, EachBoxARobotTouchesIsItsOwnEvent) {
  // Two boxes close on a standing robot from above and from the left.
  World swept = make_world({{Vec2(100, 100), Vec2(400, 400)}},
                           {box_at(Vec2(100, 120), 20, Vec2(0, -8)), box_at(Vec2(80, 100), 20, Vec2(8, 0))});
  const Vec2 stay[] = {Vec2(100, 100)};
  const auto c = swept.advance(stay);
  ASSERT_EQ(c.size(), 2U);
  for (int b = 0; b < 2; ++b) {
    EXPECT_EQ(c[static_cast<std::size_t>(b)].kind, CollisionKind::box_swept);
    EXPECT_EQ(c[static_cast<std::size_t>(b)].other, b);
  }
  // A move into two boxes is blocked by both.
  World blocked = make_world({{Vec2(100, 100), Vec2(400, 100)}},
                             {box_at(Vec2(112, 104), 6), box_at(Vec2(112, 96), 6)});
  const Vec2 into[] = {Vec2(116, 100)};
  const auto d = blocked.advance(into);
  ASSERT_EQ(d.size(), 2U);
  EXPECT_EQ(d[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(d[1].kind, CollisionKind::box_blocked);
  EXPECT_NE(d[0].other, d[1].other);
}

TEST(World, ABoxBouncingOffTheFloorIsTestedAlongItsTruePath) {
  // Side 39.5: the centre stays in y >= 19.75. From y = 40 at speed 40 it touches the
  // floor at mid-step and comes back to 39.5. The chord between its ends stays 14.75
  // above a robot on the floor (y = 5); its true path covers the robot.
  const MovingBox bouncing = box_at(Vec2(100, 40), 39.5, Vec2(0, -40));
  World standing = make_world({{Vec2(100, 5), Vec2(400, 400)}}, {bouncing});
  const Vec2 stay[] = {Vec2(100, 5)};
  const auto c = standing.advance(stay);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::box_swept);
  EXPECT_EQ(standing.state().boxes[0].center, Vec2(100, 39.5));
  // A move along the floor under the box's bounce is blocked.
  World moving = make_world({{Vec2(70, 5), Vec2(400, 5)}}, {bouncing});
  const Vec2 along[] = {Vec2(86, 5)};
  const auto d = moving.advance(along);
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0].kind, CollisionKind::box_blocked);
  EXPECT_EQ(moving.state().robots[0], Vec2(70, 5));
}

TEST(World, RobotsMovingIntoEachOtherBothStay) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}, {Vec2(130, 100), Vec2(10, 100)}});
  const Vec2 meet[] = {Vec2(113, 100), Vec2(117, 100)};  // 4 apart < 2r
  const auto c = w.advance(meet);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].kind, CollisionKind::robot);
  EXPECT_EQ(c[0].robot, 0);
  EXPECT_EQ(c[0].other, 1);
  EXPECT_EQ(w.state().robots[0], Vec2(100, 100));
  EXPECT_EQ(w.state().robots[1], Vec2(130, 100));
}

TEST(World, UndoingOneMoveCanUndoAnother) {
  // 0 and 1 collide and stay; 2 moves into 1's current spot and must stay too.
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)},
                        {Vec2(130, 100), Vec2(10, 100)},
                        {Vec2(130, 120), Vec2(130, 10)}});
  const Vec2 moves[] = {Vec2(113, 100), Vec2(117, 100), Vec2(130, 104)};
  const auto c = w.advance(moves);
  EXPECT_EQ(c.size(), 2U);
  EXPECT_EQ(w.state().robots[2], Vec2(130, 120));
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      EXPECT_GE((w.state().robots[i] - w.state().robots[j]).norm(), 10.0);
    }
  }
}

TEST(World, GhostWorldCountsContactsWithoutBlocking) {
  World w = make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(120, 100), 10)});
  const Vec2 through[] = {Vec2(116, 100)};
  const auto c = w.advance(through, /*blocking=*/false);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_FALSE(c[0].blocked);
  EXPECT_EQ(w.state().robots[0], Vec2(116, 100));
}

TEST(World, RejectsBadStates) {
  EXPECT_THROW(make_world({{Vec2(100, 100), Vec2(400, 100)}, {Vec2(105, 100), Vec2(1, 1)}}), Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    make_world({{Vec2(nan, 100), Vec2(400, 100)}});
    FAIL() << "NaN start accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robots[0].start"), std::string::npos) << e.what();
  }
  WorldConfig bad;
  bad.robot_speed = -1;
  try {
    make_world({{Vec2(100, 100), Vec2(400, 100)}}, {}, bad);
    FAIL() << "negative speed accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("world.robot_speed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_world({{Vec2(100, 100), Vec2(400, 100)}}, {box_at(Vec2(5, 100), 20)}), Error);
}

}  // namespace
}  // namespace swarmbench
