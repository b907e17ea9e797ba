#include "core/metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "experiments/simulate.hpp"
#include "scenarios/paper_problems.hpp"
#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::make_world;

Frame frame(int t, std::vector<Vec2> robots, std::vector<Vec2> goals, std::vector<std::uint8_t> captured,
            std::vector<Vec2> boxes = {}) {
  Frame f;
  f.t = t;
  f.robots = std::move(robots);
  f.goals = std::move(goals);
  f.boxes = std::move(boxes);
  f.captured = std::move(captured);
  return f;
}

// Two robots, H = 4. Robot 0 walks (0,0) -> (3,4) -> (6,8) and is captured at t = 2;
// robot 1 stays at (100,0) with its goal 10 away and is never captured.
Recording tiny_recording() {
  Recording rec;
  rec.config.horizon = 4;
  rec.box_sides = {10};
  const Vec2 g0(6, 8);
  const Vec2 g1(110, 0);
  rec.frames.push_back(frame(0, {Vec2(0, 0), Vec2(100, 0)}, {g0, g1}, {0, 0}, {Vec2(50, 50)}));
  rec.frames.push_back(frame(1, {Vec2(3, 4), Vec2(100, 0)}, {g0, g1}, {0, 0}, {Vec2(50, 50)}));
  rec.frames.push_back(frame(2, {Vec2(6, 8), Vec2(100, 3)}, {g0, g1}, {1, 0}, {Vec2(50, 50)}));
  rec.frames.push_back(frame(3, {Vec2(6, 8), Vec2(100, 0)}, {g0, g1}, {1, 0}, {Vec2(50, 50)}));
  rec.frames.push_back(frame(4, {Vec2(6, 8), Vec2(100, 0)}, {g0, g1}, {1, 0}, {Vec2(50, 50)}));
  rec.collisions.push_back({3, 1, 0, CollisionKind::box_blocked, true});
  rec.collisions.push_back({3, 0, 1, CollisionKind::robot, true});
  rec.collisions.push_back({4, 1, -1, CollisionKind::wall, true});
  rec.evaluations = {2, 2, 1, 1};
  rec.planning_seconds = {0.5, 0.25, 0.125, 0.125};
  return rec;
}

TEST(Metrics, PathLengthsAndTpd) {
  const std::vector<double> ideal{8.0, 0.0};
  const EpisodeMetrics m = compute_metrics(tiny_recording(), ideal);
  EXPECT_DOUBLE_EQ(m.path_length[0], 10.0);
  EXPECT_DOUBLE_EQ(m.path_length[1], 6.0);  // up 3 and back
  EXPECT_DOUBLE_EQ(m.tpd, 2.0 + 6.0);
  EXPECT_EQ(m.capture_step[0], 2);
  EXPECT_EQ(m.capture_step[1], -1);
  EXPECT_EQ(m.captured, 1);
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.steps, 4);
}

TEST(Metrics, UtdCurveAndAutd) {
  const std::vector<double> ideal{8.0, 0.0};
  const EpisodeMetrics m = compute_metrics(tiny_recording(), ideal);
  ASSERT_EQ(m.utd.size(), 5U);
  EXPECT_DOUBLE_EQ(m.utd[0], 10.0 + 10.0);
  EXPECT_DOUBLE_EQ(m.utd[1], 5.0 + 10.0);
  EXPECT_DOUBLE_EQ(m.utd[2], 0.0 + std::hypot(10.0, 3.0));  // captured adds 0
  EXPECT_DOUBLE_EQ(m.utd[3], 10.0);
  EXPECT_DOUBLE_EQ(m.autd, (15.0 + std::hypot(10.0, 3.0) + 10.0 + 10.0) / 4.0);
}

TEST(Metrics, CollisionsClearanceAndCost) {
  const std::vector<double> ideal{8.0, 0.0};
  const EpisodeMetrics m = compute_metrics(tiny_recording(), ideal);
  EXPECT_EQ(m.collisions.boxes(), 1);
  EXPECT_EQ(m.collisions.robot, 1);
  EXPECT_EQ(m.collisions.box_blocked, 1);
  EXPECT_EQ(m.collisions.box_swept, 0);
  EXPECT_EQ(m.collisions.wall, 1);
  EXPECT_EQ(m.collisions.total(), 3);
  // Per robot; the robot-robot collision counts for both of the pair.
  ASSERT_EQ(m.robot_collisions.size(), 2U);
  EXPECT_EQ(m.robot_collisions[0].total(), 1);
  EXPECT_EQ(m.robot_collisions[0].robot, 1);
  EXPECT_EQ(m.robot_collisions[1].box_blocked, 1);
  EXPECT_EQ(m.robot_collisions[1].robot, 1);
  EXPECT_EQ(m.robot_collisions[1].wall, 1);
  EXPECT_EQ(m.evaluations, 6U);
  EXPECT_DOUBLE_EQ(m.planning_seconds, 1.0);
  // Box [45,55]^2. Robot 0's capture frame counts (the world checks contacts there):
  // its nearest is (6,8) at t = 2, to the corner (45,45), minus r; after it, none.
  EXPECT_DOUBLE_EQ(m.min_clearance_obstacle, std::hypot(39.0, 37.0) - 5.0);
  EXPECT_DOUBLE_EQ(m.min_clearance_robot, std::hypot(94.0, 5.0) - 10.0);
}

TEST(Metrics, IdealPursuerOnAStaticGoal) {
  const World w = make_world({{Vec2(100, 100), Vec2(148, 100)}});
  const auto ideal = ideal_path_lengths(w);
  EXPECT_NEAR(ideal[0], 48.0, 1e-12);
}

TEST(Metrics, IdealPursuerChasesAMovingGoal) {
  // Goal flees along x at 4 per step; the pursuer gains 12 per step from 120 behind.
  const World w = make_world({{Vec2(100, 250), Vec2(220, 250), Vec2(4, 0)}});
  const auto ideal = ideal_path_lengths(w);
  EXPECT_NEAR(ideal[0], 160.0, 1e-9);  // 10 steps of 16: the goal is caught at x = 260
}

TEST(Metrics, OracleAtpdIsExactlyZero) {
  for (const int problem : {1, 7, 13, 19, 25}) {
    for (const int run : {1, 2}) {
      SimulateRequest rq;
      rq.problem = problem;
      rq.run = run;
      rq.algorithm = "oracle";
      rq.scenario = paper_problem(problem);
      const SimulateResult r = simulate(rq);
      EXPECT_EQ(r.metrics.tpd, 0.0) << "problem " << problem << " run " << run;
      EXPECT_TRUE(r.metrics.success);
    }
  }
}

TEST(Metrics, OracleAutdBeatsTheBaselinesOnAverage) {
  // Pure pursuit of the true goal is no strict bound on AUTD (an interception course can
  // do better; docs/protocol.md), but over several worlds it must beat planners that are
  // blocked by obstacles and see only predictions.
  double oracle = 0;
  double greedy = 0;
  double random = 0;
  for (const int run : {1, 2, 3, 4}) {
    SimulateRequest rq;
    rq.problem = 3;
    rq.run = run;
    rq.scenario = paper_problem(3);
    rq.algorithm = "oracle";
    oracle += simulate(rq).metrics.autd;
    rq.algorithm = "greedy";
    greedy += simulate(rq).metrics.autd;
    rq.algorithm = "random";
    random += simulate(rq).metrics.autd;
  }
  EXPECT_LT(oracle, greedy);
  EXPECT_LT(oracle, random);
}

}  // namespace
}  // namespace swarmbench
