#include "core/box_sweep.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/world.hpp"

namespace swarmbench {
namespace {

MovingBox moved(MovingBox b, double width) {
  advance_box(b, width);
  return b;
}

TEST(BoxSweep, AStepWithoutABounceIsOnePieceAndTheClassicSweptTest) {
  const MovingBox b{Vec2(100, 100), 20, Vec2(5, -3)};
  const BoxSweep s(b, moved(b, 500).center, 500);
  EXPECT_EQ(s.pieces(), 1);
  const Vec2 p0(80, 80);
  const Vec2 p1(95, 85);
  EXPECT_EQ(s.distance(p0, p1), swept_box_distance(p0, p1, s.before(), s.after()));
}

TEST(BoxSweep, ABounceSplitsTheStep) {
  // Centre kept in [10, 490]: from 485 at +10 it meets the wall at half a step.
  const MovingBox b{Vec2(485, 250), 20, Vec2(10, 0)};
  const BoxSweep s(b, moved(b, 500).center, 500);
  EXPECT_EQ(s.pieces(), 2);
  EXPECT_EQ(s.after().center(), Vec2(485, 250));
  // A robot standing at x = 496 is 1 from the box at both ends; at mid-step the box's
  // face is at the wall, past the robot.
  EXPECT_EQ(s.distance(Vec2(496, 250), Vec2(496, 250)), 0.0);
  EXPECT_EQ(swept_box_distance(Vec2(496, 250), Vec2(496, 250), s.before(), s.after()), 1.0);
}

TEST(BoxSweep, ACornerBounceFlipsBothAxesAtOnce) {
  const MovingBox b{Vec2(485, 485), 20, Vec2(10, 10)};
  const BoxSweep s(b, moved(b, 500).center, 500);
  EXPECT_EQ(s.pieces(), 2);
  EXPECT_EQ(s.after().center(), Vec2(485, 485));
  // At mid-step the box fills the corner; at both ends its corner is sqrt(18) away.
  EXPECT_EQ(s.distance(Vec2(498, 498), Vec2(498, 498)), 0.0);
  EXPECT_NEAR(swept_box_distance(Vec2(498, 498), Vec2(498, 498), s.before(), s.after()), std::sqrt(18.0), 1e-12);
}

TEST(BoxSweep, ABoxFasterThanItsCorridorBouncesManyTimes) {
  // Side 480 in a 500-wide world: the centre is kept in [240, 260]; at speed 100 it
  // meets a wall five times in one step.
  const MovingBox b{Vec2(250, 250), 480, Vec2(100, 0)};
  const BoxSweep s(b, moved(b, 500).center, 500);
  EXPECT_EQ(s.pieces(), 6);
  EXPECT_EQ(s.after().center(), Vec2(250, 250));
}

TEST(BoxSweep, GoingDeeperIsMeasuredAgainstTheMovingBox) {
  const MovingBox still{Vec2(120, 100), 20, Vec2::Zero()};
  const BoxSweep s(still, still.center, 500);
  EXPECT_TRUE(s.deepens(Vec2(106, 100), Vec2(112, 100)));   // towards the face
  EXPECT_FALSE(s.deepens(Vec2(106, 100), Vec2(100, 100)));  // away
  EXPECT_FALSE(s.deepens(Vec2(106, 108), Vec2(106, 92)));   // along the face
  EXPECT_TRUE(s.deepens(Vec2(125, 100), Vec2(118, 100)));   // inside, towards the centre
  EXPECT_FALSE(s.deepens(Vec2(125, 100), Vec2(135, 100)));  // inside, out the near face
  const MovingBox closing{Vec2(120, 100), 20, Vec2(-8, 0)};
  const BoxSweep c(closing, moved(closing, 500).center, 500);
  EXPECT_TRUE(c.deepens(Vec2(106, 100), Vec2(102, 100)));  // backs away slower than the box comes
  EXPECT_FALSE(c.deepens(Vec2(106, 100), Vec2(96, 100)));  // faster
}

TEST(BoxSweep, GoingDeeperAfterABounceIsSeen) {
  // The box leaves a robot touching its left face, bounces off the right wall at half
  // a step and comes back at it; the robot stands still relative to the world.
  const MovingBox b{Vec2(475, 250), 20, Vec2(30, 0)};
  const BoxSweep s(b, moved(b, 500).center, 500);
  ASSERT_EQ(s.pieces(), 2);
  EXPECT_FALSE(s.deepens(Vec2(462, 250), Vec2(462, 250)));  // moves with nothing: ends where it began
  EXPECT_TRUE(s.deepens(Vec2(462, 250), Vec2(470, 250)));   // a move on meets the returning box deeper
}

}  // namespace
}  // namespace swarmbench
