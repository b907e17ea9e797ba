#include "core/step_problem.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

// A hand-built step: robots and predicted goals, boxes per robot, visited points.
struct Step {
  WorldConfig world;
  StepProblemParams params;
  Knowledge knowledge;
  std::vector<LocalTabuList> local;
  GlobalTabuList global{0, 8};

  Step(std::vector<Vec2> robots, std::vector<Vec2> goals_next) {
    knowledge.robots = robots;
    knowledge.goals = goals_next;
    knowledge.goals_next = std::move(goals_next);
    knowledge.active.assign(robots.size(), 1);
    knowledge.visible.resize(robots.size());
    local.resize(robots.size());
    global = GlobalTabuList(static_cast<int>(robots.size()), params.memory);
  }

  StepProblem problem(std::vector<int> decision) const {
    return StepProblem({&world, &params, &knowledge, &local, &global, std::move(decision),
                        knowledge.robots});
  }
};

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double d : v) x(i++) = d;
  return x;
}

TEST(StepProblem, StraightAtTheGoalIsEquationFour) {
  const Step s({Vec2(100, 100)}, {Vec2(200, 100)});
  const StepProblem p = s.problem({0});
  const FitnessTerms t = p.terms(vec({0.0}));
  EXPECT_DOUBLE_EQ(t.distance, 16.0 + 84.0);  // v_i + ||p'_i - g_i||
  EXPECT_EQ(t.hard_count, 0);
  EXPECT_EQ(t.soft_hits, 0);
  EXPECT_DOUBLE_EQ(t.fitness, 100.0);
  EXPECT_NEAR(p.next_positions(vec({0.0}))[0].x(), 116.0, 1e-12);
}

TEST(StepProblem, HeadingOffsetTurnsTheMove) {
  const Step s({Vec2(100, 100)}, {Vec2(200, 100)});
  const StepProblem p = s.problem({0});
  const Vec2 q = p.next_positions(vec({std::numbers::pi / 2}))[0];  // eq. (3)
  EXPECT_NEAR(q.x(), 100.0, 1e-12);
  EXPECT_NEAR(q.y(), 116.0, 1e-12);
  EXPECT_NEAR(p.terms(vec({std::numbers::pi / 2})).distance, 16.0 + std::hypot(100.0, 16.0), 1e-9);
}

TEST(StepProblem, SpeedIsCappedByTheDistanceToTheGoal) {
  const Step s({Vec2(100, 100)}, {Vec2(106, 108)});  // 10 away
  const StepProblem p = s.problem({0});
  EXPECT_NEAR(p.terms(vec({0.0})).distance, 10.0, 1e-12);
  EXPECT_NEAR((p.next_positions(vec({0.0}))[0] - Vec2(106, 108)).norm(), 0.0, 1e-12);
}

TEST(StepProblem, CentralizedSumsOverRobots) {
  const Step s({Vec2(100, 100), Vec2(300, 300)}, {Vec2(200, 100), Vec2(300, 200)});
  const StepProblem p = s.problem({0, 1});
  EXPECT_EQ(p.dimension(), 2);
  EXPECT_DOUBLE_EQ(p.terms(vec({0.0, 0.0})).distance, (16.0 + 84.0) + (16.0 + 84.0));
  EXPECT_EQ(p.lower_bounds(), Eigen::VectorXd::Constant(2, -std::numbers::pi));
  EXPECT_EQ(p.upper_bounds(), Eigen::VectorXd::Constant(2, std::numbers::pi));
}

TEST(StepProblem, LocalTabuIsAHardConstraintWithDepth) {
  Step s({Vec2(100, 100)}, {Vec2(200, 100)});
  s.local[0].regions.push_back(Box{Vec2(110, 95), Vec2(130, 105)});  // on the straight path
  const StepProblem p = s.problem({0});
  const FitnessTerms t = p.terms(vec({0.0}));
  EXPECT_EQ(t.hard_count, 1);
  EXPECT_DOUBLE_EQ(t.hard_depth, 5.0 + 1.0);  // distance 0, clearance r + margin
  EXPECT_DOUBLE_EQ(t.fitness, 100.0 + 1e4 * (1 + 6.0));
  // Heading straight away from the box: free.
  EXPECT_EQ(p.terms(vec({std::numbers::pi})).hard_count, 0);
}

TEST(StepProblem, TeammatesTooCloseViolate) {
  // Both head for (150, 100) from 30 apart: p' are 8 apart (< 2r + margin = 11).
  const Step s({Vec2(130, 100), Vec2(170, 100)}, {Vec2(300, 100), Vec2(0, 100)});
  const StepProblem both = s.problem({0, 1});
  Eigen::VectorXd x = vec({0.0, 0.0});
  const FitnessTerms t = both.terms(x);
  EXPECT_EQ(t.hard_count, 1);
  EXPECT_NEAR(t.hard_depth, 11.0 - 8.0, 1e-12);
  // Decentralized: robot 1 alone, robot 0 fixed at its current position 40 away.
  const StepProblem one = s.problem({1});
  EXPECT_EQ(one.terms(vec({0.0})).hard_count, 0);  // p'_1 = 154: 24 from 130
}

TEST(StepProblem, TeammatesSwappingPlacesViolateLikeInTheWorld) {
  // End positions 16 apart (>= 11), but the paths pass through each other: the swept
  // test, the world's own, sees them meet (depth: 11 - 0).
  const Step s({Vec2(100, 100), Vec2(116, 100)}, {Vec2(200, 100), Vec2(0, 100)});
  const StepProblem both = s.problem({0, 1});
  const Eigen::VectorXd x = vec({0.0, 0.0});
  const std::vector<Vec2> next = both.next_positions(x);
  ASSERT_NEAR((next[0] - Vec2(116, 100)).norm(), 0.0, 1e-12);
  ASSERT_NEAR((next[1] - Vec2(100, 100)).norm(), 0.0, 1e-12);
  const FitnessTerms t = both.terms(x);
  EXPECT_EQ(t.hard_count, 1);
  EXPECT_NEAR(t.hard_depth, 11.0, 1e-12);
  // Passing side by side 12 apart: no violation.
  const Step side({Vec2(100, 100), Vec2(116, 112)}, {Vec2(200, 100), Vec2(0, 112)});
  EXPECT_EQ(side.problem({0, 1}).terms(x).hard_count, 0);
}

TEST(StepProblem, LeavingTheWorkspaceViolates) {
  const Step s({Vec2(8, 100)}, {Vec2(200, 100)});
  const StepProblem p = s.problem({0});
  const FitnessTerms t = p.terms(vec({std::numbers::pi}));  // to x = -8: 13 below r
  EXPECT_EQ(t.hard_count, 1);
  EXPECT_NEAR(t.hard_depth, 13.0, 1e-9);
}

TEST(StepProblem, RevisitingIsASoftPenalty) {
  Step s({Vec2(100, 100)}, {Vec2(200, 100)});
  s.global.visit(0, Vec2(117, 101));  // within rho = 4 of p' = (116, 100)
  s.global.visit(0, Vec2(100, 100));  // the current position: 16 away
  const StepProblem p = s.problem({0});
  const FitnessTerms t = p.terms(vec({0.0}));
  EXPECT_EQ(t.soft_hits, 1);
  EXPECT_DOUBLE_EQ(t.fitness, 100.0 + 16.0);  // mu = v
}

TEST(StepProblem, BatchEvaluationMatchesAndIsCounted) {
  Step s({Vec2(100, 100), Vec2(300, 300)}, {Vec2(200, 100), Vec2(300, 200)});
  s.local[1].regions.push_back(Box{Vec2(290, 280), Vec2(310, 290)});
  const StepProblem p = s.problem({0, 1});
  Eigen::MatrixXd X(2, 3);
  X << 0.0, 1.0, -2.0, 0.0, 0.5, 3.0;
  Eigen::VectorXd f(3);
  p.evaluate(X, f);
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_EQ(f(j), p.terms(X.col(j)).fitness);
  EXPECT_EQ(p.evaluations(), 3U);
  p.evaluate(X.leftCols(2), f.head(2));
  EXPECT_EQ(p.evaluations(), 5U);
}

// The tabu screen, checked with and without culprits (the two must agree).
bool tabu(const StepProblem& p, const Eigen::VectorXd& x, std::vector<std::uint8_t>& culprits,
          ScreenScope scope = ScreenScope::hard_and_soft) {
  const bool with = p.is_tabu(x, &culprits, scope);
  EXPECT_EQ(with, p.is_tabu(x, nullptr, scope));
  EXPECT_EQ(culprits.size(), static_cast<std::size_t>(x.size()));
  return with;
}

using Flags = std::vector<std::uint8_t>;

TEST(StepProblem, IsTabuBlamesTheRobotWhoseMoveCrossesItsLocalList) {
  Step s({Vec2(100, 100), Vec2(300, 300)}, {Vec2(200, 100), Vec2(300, 200)});
  const Box box{Vec2(110, 95), Vec2(130, 105)};  // on robot 0's straight path only
  s.local[0].regions.push_back(box);
  s.local[1].regions.push_back(box);  // robot 1 knows it too, but its path is far
  const StepProblem p = s.problem({0, 1});
  Flags c;
  EXPECT_TRUE(tabu(p, vec({0.0, 0.0}), c));
  EXPECT_EQ(c, (Flags{1, 0}));
  EXPECT_TRUE(tabu(p, vec({0.0, 0.0}), c, ScreenScope::hard));  // a hard constraint
  EXPECT_EQ(c, (Flags{1, 0}));
  EXPECT_FALSE(tabu(p, vec({std::numbers::pi / 2, 0.0}), c));  // to (100, 116): 10 from the box
  EXPECT_EQ(c, (Flags{0, 0}));
  EXPECT_FALSE(tabu(p, vec({std::numbers::pi, 1.0}), c));
  // Culprits are per decision slot, not per robot index.
  const StepProblem swapped = s.problem({1, 0});
  EXPECT_TRUE(tabu(swapped, vec({0.0, 0.0}), c));
  EXPECT_EQ(c, (Flags{0, 1}));
  EXPECT_TRUE(tabu(s.problem({0}), vec({0.0}), c));
  EXPECT_FALSE(tabu(s.problem({1}), vec({0.0}), c));
}

TEST(StepProblem, IsTabuFlagsRevisitsOnlyWithTheSoftScope) {
  Step s({Vec2(100, 100)}, {Vec2(200, 100)});
  s.global.visit(0, Vec2(100, 100));      // the current position
  s.global.visit(0, Vec2(116, 104.5));    // 4.5 from p' = (116, 100): outside rho = 4
  const StepProblem p = s.problem({0});
  Flags c;
  EXPECT_FALSE(tabu(p, vec({0.0}), c));
  s.global.visit(0, Vec2(117, 101));  // sqrt(2) from p'
  const StepProblem later = s.problem({0});  // a problem reads its lists when it is made
  EXPECT_TRUE(tabu(later, vec({0.0}), c));
  EXPECT_EQ(c, (Flags{1}));
  EXPECT_FALSE(tabu(later, vec({0.0}), c, ScreenScope::hard));
  EXPECT_EQ(c, (Flags{0}));
  EXPECT_FALSE(tabu(later, vec({std::numbers::pi / 2}), c));  // another landing point
}

TEST(StepProblem, IsTabuIgnoresARegionTheRobotAlreadyStandsIn) {
  Step s({Vec2(100, 100), Vec2(300, 300)}, {Vec2(200, 100), Vec2(300, 200)});
  s.local[0].regions.push_back(Box{Vec2(103, 95), Vec2(113, 105)});   // 3 from robot 0 (< r + margin)
  s.local[1].regions.push_back(Box{Vec2(295, 280), Vec2(305, 290)});  // 10 from robot 1, on its path
  const StepProblem p = s.problem({0, 1});
  Flags c;
  EXPECT_TRUE(tabu(p, vec({0.0, 0.0}), c));
  EXPECT_EQ(c, (Flags{0, 1}));
  EXPECT_FALSE(tabu(p, vec({0.0, std::numbers::pi}), c));
  EXPECT_EQ(p.terms(vec({0.0, 0.0})).hard_count, 2);  // F still penalizes both
  // Any other region on robot 0's path still counts.
  s.local[0].regions.push_back(Box{Vec2(108, 112), Vec2(116, 122)});
  EXPECT_FALSE(tabu(s.problem({0}), vec({0.0}), c));  // not on the straight path
  EXPECT_TRUE(tabu(s.problem({0}), vec({std::numbers::pi / 3}), c));  // towards the new box
}

TEST(StepProblem, IsTabuNeverBlamesTheCurrentPosition) {
  // The goal is 2 away: the move is short and lands within rho of where the robot is.
  Step s({Vec2(100, 100)}, {Vec2(102, 100)});
  s.global.visit(0, Vec2(100, 100));
  Flags c;
  EXPECT_FALSE(tabu(s.problem({0}), vec({0.0}), c));
  s.global.visit(0, Vec2(103, 100));  // an earlier visit 1 from p': that one is tabu
  EXPECT_TRUE(tabu(s.problem({0}), vec({0.0}), c));

  // rho = 160: every landing point is within rho of the current position, the only entry.
  Step far({Vec2(100, 100)}, {Vec2(200, 100)});
  far.params.revisit_radius_per_v = 10.0;
  far.global.visit(0, Vec2(100, 100));
  const StepProblem p = far.problem({0});
  for (const double d : {-3.0, -1.0, 0.0, 0.5, 2.0, 3.1}) EXPECT_FALSE(tabu(p, vec({d}), c)) << d;
  EXPECT_EQ(p.terms(vec({0.0})).soft_hits, 1);  // F still counts it
}

TEST(StepProblemParams, ValidationNamesTheField) {
  StepProblemParams bad;
  bad.budget_per_robot = 0;
  try {
    bad.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("problem.budget_per_robot"), std::string::npos);
  }
  bad = {};
  bad.margin = std::nan("");
  EXPECT_THROW(bad.validate(), Error);
}

}  // namespace
}  // namespace swarmbench
