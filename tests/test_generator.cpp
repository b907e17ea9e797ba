#include "scenarios/generator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PaperProblems, TableOneSizes) {
  EXPECT_EQ(paper_problem(1).robots, 5);
  EXPECT_EQ(paper_problem(1).obstacles, 10);
  EXPECT_EQ(paper_problem(5).obstacles, 50);
  EXPECT_EQ(paper_problem(6).robots, 10);
  EXPECT_EQ(paper_problem(6).obstacles, 10);
  EXPECT_EQ(paper_problem(7).robots, 10);
  EXPECT_EQ(paper_problem(7).obstacles, 20);
  EXPECT_EQ(paper_problem(25).robots, 25);
  EXPECT_EQ(paper_problem(25).obstacles, 50);
  for (int p = 1; p <= 25; ++p) {
    EXPECT_EQ(paper_problem(p).world.robot_speed, 16.0);
    EXPECT_EQ(paper_problem(p).world.horizon, 150);
  }
  EXPECT_NE(error_of([] { paper_problem(26); }).find("problem"), std::string::npos);
  EXPECT_THROW(paper_problem(0), Error);
}

TEST(Generator, PlacementRulesHoldOverManySeeds) {
  const ScenarioParams p = paper_problem(25);
  const double w = p.world.width;
  const double r = p.world.robot_radius;
  const double v = p.world.robot_speed;
  for (int run = 1; run <= 40; ++run) {
    const World world = seeded_world(p, 99, 25, run);
    const WorldState& s = world.state();
    ASSERT_EQ(s.robots.size(), 25U);
    ASSERT_EQ(s.boxes.size(), 50U);
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      for (const Vec2& q : {s.robots[i], s.goals[i].position}) {
        EXPECT_GE(q.minCoeff(), 0.05 * w);
        EXPECT_LE(q.maxCoeff(), 0.95 * w);
      }
      EXPECT_GE((s.robots[i] - s.goals[i].position).norm(), 0.5 * w);
      EXPECT_LE(s.goals[i].velocity.norm(), 0.25 * v);
      for (std::size_t j = 0; j < i; ++j) EXPECT_GE((s.robots[i] - s.robots[j]).norm(), 4 * r);
      for (const MovingBox& b : s.boxes) EXPECT_GE(point_box_distance(s.robots[i], b.shape()), r);
    }
    for (const MovingBox& b : s.boxes) {
      EXPECT_GE(b.side, 20.0);
      EXPECT_LE(b.side, 40.0);
      EXPECT_LE(b.velocity.norm(), 0.5 * v);
      EXPECT_GE(b.shape().lo.minCoeff(), 0.0);
      EXPECT_LE(b.shape().hi.maxCoeff(), w);
    }
  }
}

TEST(Generator, DrawsFollowTheirDistributions) {
  // 2000 boxes: side ~ U[20, 40] (mean 30, sd 5.8), speed ~ U[0, 8] (mean 4, sd 2.3).
  ScenarioParams p;
  p.robots = 1;
  p.obstacles = 2000;
  p.world.width = 5000;
  const World world = generate_world(p, 1234);
  double side = 0;
  double speed = 0;
  double heading_x = 0;
  for (const MovingBox& b : world.state().boxes) {
    side += b.side;
    speed += b.velocity.norm();
    heading_x += b.velocity.norm() > 0 ? b.velocity.x() / b.velocity.norm() : 0.0;
  }
  const double n = 2000;
  EXPECT_NEAR(side / n, 30.0, 0.7);   // > 5 standard errors
  EXPECT_NEAR(speed / n, 4.0, 0.3);
  EXPECT_NEAR(heading_x / n, 0.0, 0.1);  // headings uniform: mean cosine 0 (se 0.016)
}

TEST(Generator, BoxSpeedsFollowTheirMinimumAndMaximum) {
  // speed ~ U[min, max] * v: with min = max every box moves at that speed; with min = 0.25
  // and max = 0.5 (v = 16), 2000 boxes have mean speed 6 (sd 1.15, se 0.026).
  ScenarioParams p;
  p.robots = 1;
  p.obstacles = 2000;
  p.world.width = 5000;
  p.box_speed_min_per_v = p.box_speed_max_per_v = 0.5;
  const World fixed = generate_world(p, 7);
  for (const MovingBox& b : fixed.state().boxes) EXPECT_NEAR(b.velocity.norm(), 8.0, 1e-12);
  p.box_speed_min_per_v = 0.25;
  double low = INFINITY;
  double sum = 0;
  const World ranged = generate_world(p, 8);
  for (const MovingBox& b : ranged.state().boxes) {
    low = std::min(low, b.velocity.norm());
    sum += b.velocity.norm();
  }
  EXPECT_GE(low, 4.0 - 1e-12);
  EXPECT_NEAR(sum / 2000, 6.0, 0.15);
  p.box_speed_min_per_v = 0.6;  // above the maximum
  EXPECT_NE(error_of([&] { p.validate(); }).find("scenario.box_speed_min_per_v: 0.6 is out of range; allowed [0, 0.5]"),
            std::string::npos);
}

TEST(Generator, SameSeedSameWorldOtherRunOtherWorld) {
  const ScenarioParams p = paper_problem(12);
  const World a = seeded_world(p, 1, 12, 3);
  const World b = seeded_world(p, 1, 12, 3);
  const World c = seeded_world(p, 1, 12, 4);
  EXPECT_EQ(a.state().robots, b.state().robots);
  EXPECT_EQ(a.state().boxes[7].center, b.state().boxes[7].center);
  EXPECT_NE(a.state().robots, c.state().robots);
}

TEST(Generator, AWorldIsTheSameBitsWhateverTheCompiler) {
  // Pinned from the GCC build that made every stored result; the sanitizer pass builds
  // with clang, where draws passed as arguments of one call were made in the other order.
  const World a = seeded_world(paper_problem(12), 1, 12, 3);
  EXPECT_EQ(a.state().boxes[0].center, Vec2(0x1.369f5102b0a05p+8, 0x1.1248d3aae2b3ep+5));
  EXPECT_EQ(a.state().robots[0], Vec2(0x1.4f0c8ad89ca2ap+6, 0x1.e7bf79345c48ap+7));
  EXPECT_EQ(a.state().goals[0].position, Vec2(0x1.9bdb78dd9c4f6p+8, 0x1.8a0ea28c19e36p+7));
}

TEST(Generator, ImpossiblePlacementFailsFastWithTheParameters) {
  ScenarioParams p;
  p.robots = 1000;  // 4r spacing cannot fit 1000 starts in 450 x 450
  const auto start = std::chrono::steady_clock::now();
  const std::string e = error_of([&] { generate_world(p, 1); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(e.find("scenario.placement"), std::string::npos) << e;
  EXPECT_NE(e.find("robots=1000"), std::string::npos) << e;
  EXPECT_LT(seconds, 60.0);  // bounded tries, not a hang (a loose guard, not a speed target)
}

TEST(Generator, ValidationNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    std::function<void(ScenarioParams&)> spoil;
  };
  const std::vector<Case> cases{
      {"scenario.robots", [](ScenarioParams& p) { p.robots = 0; }},
      {"scenario.robots", [](ScenarioParams& p) { p.robots = -3; }},
      {"scenario.obstacles", [](ScenarioParams& p) { p.obstacles = -1; }},
      {"world.robot_speed", [nan](ScenarioParams& p) { p.world.robot_speed = nan; }},
      {"world.robot_speed", [](ScenarioParams& p) { p.world.robot_speed = -16; }},
      {"world.width", [](ScenarioParams& p) { p.world.width = -500; }},
      {"world.robot_radius", [nan](ScenarioParams& p) { p.world.robot_radius = nan; }},
      {"world.horizon", [](ScenarioParams& p) { p.world.horizon = 0; }},
      {"world.sensing_range", [](ScenarioParams& p) { p.world.sensing_range = -1; }},
      {"scenario.box_side_max", [](ScenarioParams& p) { p.box_side_max = 10; }},
      {"scenario.box_speed_max_per_v", [](ScenarioParams& p) { p.box_speed_max_per_v = std::numeric_limits<double>::infinity(); }},
  };
  for (const auto& c : cases) {
    ScenarioParams p;
    c.spoil(p);
    const std::string e = error_of([&] { generate_world(p, 1); });
    EXPECT_NE(e.find(c.field), std::string::npos) << c.field << " -> '" << e << "'";
    EXPECT_NE(e.find("allowed"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace swarmbench
