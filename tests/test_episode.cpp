#include "core/episode.hpp"

#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "algorithms/baselines.hpp"
#include "algorithms/registry.hpp"
#include "core/metrics.hpp"
#include "scenarios/paper_problems.hpp"
#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::box_at;
using testing::make_world;

bool same_frames(const Recording& a, const Recording& b) {
  if (a.frames.size() != b.frames.size()) return false;
  for (std::size_t t = 0; t < a.frames.size(); ++t) {
    if (a.frames[t].robots != b.frames[t].robots || a.frames[t].goals != b.frames[t].goals ||
        a.frames[t].boxes != b.frames[t].boxes || a.frames[t].captured != b.frames[t].captured) {
      return false;
    }
  }
  return true;
}

TEST(Episode, GreedyReachesStaticGoalsInAnEmptyWorld) {
  const World w = make_world({{Vec2(100, 100), Vec2(148, 100)}, {Vec2(400, 400), Vec2(400, 300)}});
  GreedyPolicy greedy({});
  const Recording rec = run_episode(w, greedy, {});
  // Robot 0 needs 3 steps (48 / 16); robot 1 is 4 <= r short after 6 (100 - 96).
  EXPECT_EQ(rec.steps(), 6);
  EXPECT_EQ(rec.frames.back().captured, (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(rec.frames[3].captured[0], 1);
  for (const auto e : rec.evaluations) EXPECT_EQ(e, 0U);
}

// Greedy, the policy, moves bit for bit as the searcher that evaluates x = 0 once did at
// numerics 1 (both use libm's sine); at numerics 2 the searcher's positions come from
// SLEEF's (docs/protocol.md §8.1) and agree to within rounding (1e-9 over 40 steps).
class ZeroMove final : public Optimizer {
 public:
  std::string name() const override { return "zero"; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd&, Rng&) override {
    double f = 0.0;
    evaluator.evaluate(Eigen::VectorXd::Zero(evaluator.dimension()), f);
  }
};

TEST(Episode, GreedyMovesAsTheSearcherOfXZero) {
  ScenarioParams params = paper_problem(13);
  params.world.horizon = 40;
  for (int run = 1; run <= 3; ++run) {
    const World w = seeded_world(params, 1, 13, run);
    for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
      for (const Numerics numerics : {Numerics::v1, Numerics::v2}) {
        EpisodeOptions options;
        options.mode = mode;
        options.numerics = numerics;
        GreedyPolicy greedy({});
        ZeroMove zero;
        Rng rng(1, numerics);
        const Recording a = run_episode(w, greedy, options);
        const Recording b = run_episode(w, zero, options, rng);
        ASSERT_EQ(a.steps(), b.steps()) << run;
        for (int t = 0; t <= a.steps(); ++t) {
          if (numerics == Numerics::v1) {
            EXPECT_EQ(a.frames[t].robots, b.frames[t].robots) << run << " t " << t;
            continue;
          }
          for (std::size_t i = 0; i < a.frames[t].robots.size(); ++i) {
            EXPECT_LT((a.frames[t].robots[i] - b.frames[t].robots[i]).norm(), 1e-9) << run << " t " << t;
          }
        }
      }
    }
  }
}

// A local policy (core/local_policy.hpp) for the test: every robot straight at its
// predicted goal at `fraction` of the speed.
class StraightAt final : public LocalPolicy {
 public:
  explicit StraightAt(double fraction) : fraction_(fraction) {}
  std::string name() const override { return "straight"; }
  std::vector<Vec2> next_positions(const Knowledge& k, const WorldConfig& config) override {
    ++calls;
    std::vector<Vec2> next = k.robots;
    for (std::size_t i = 0; i < next.size(); ++i) {
      const Vec2 to = k.goals_next[i] - k.robots[i];
      const double step = std::min(fraction_ * config.robot_speed, to.norm());
      if (step > 0.0) next[i] += step * to.normalized();
    }
    return next;
  }
  int calls = 0;

 private:
  double fraction_;
};

TEST(Episode, ALocalPolicyPlansWithoutEvaluationsAndWithinTheSpeed) {
  const World w = make_world({{Vec2(100, 100), Vec2(148, 100)}, {Vec2(400, 400), Vec2(400, 300)}});
  StraightAt half(0.5);
  const Recording rec = run_episode(w, half, {});
  EXPECT_EQ(half.calls, rec.steps());
  EXPECT_EQ(rec.steps(), 12);  // robot 1: 96 of 100 at 8 per step, then within r
  EXPECT_EQ(rec.frames.back().captured, (std::vector<std::uint8_t>{1, 1}));
  for (int t = 0; t < rec.steps(); ++t) {
    EXPECT_EQ(rec.evaluations[t], 0U);
    EXPECT_EQ(rec.screens[t], 0U);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LE((rec.frames[t + 1].robots[i] - rec.frames[t].robots[i]).norm(), 8.0 + 1e-9);
    }
  }
  // Faster than v is refused.
  StraightAt too_fast(1.5);
  EXPECT_THROW(run_episode(w, too_fast, {}), std::logic_error);
}

TEST(Episode, RandomSearchSpendsExactlyTheBudget) {
  const World w = seeded_world(paper_problem(6), 1, 6, 1);
  for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
    RandomSearch random;
    Rng rng(3);
    EpisodeOptions options;
    options.mode = mode;
    const Recording rec = run_episode(w, random, options, rng);
    ASSERT_GT(rec.steps(), 0);
    for (int t = 0; t < rec.steps(); ++t) {
      int active = 0;
      for (const auto c : rec.frames[t].captured) active += c == 0 ? 1 : 0;
      EXPECT_EQ(rec.evaluations[t], 80U * static_cast<unsigned>(active)) << "step " << t;
    }
  }
}

TEST(Episode, SameSeedSameEpisode) {
  const World w = seeded_world(paper_problem(8), 5, 8, 2);
  RandomSearch a;
  RandomSearch b;
  Rng ra(11);
  Rng rb(11);
  const Recording x = run_episode(w, a, {}, ra);
  const Recording y = run_episode(w, b, {}, rb);
  EXPECT_TRUE(same_frames(x, y));
  Rng rc(12);
  RandomSearch c;
  EXPECT_FALSE(same_frames(x, run_episode(w, c, {}, rc)));
}

TEST(Episode, SearchAvoidsABoxThatGreedyHits) {
  // A wide static box stands between robot and goal; greedy is blocked, search is not.
  const World w = make_world({{Vec2(100, 250), Vec2(400, 250)}}, {box_at(Vec2(200, 250), 60)});
  GreedyPolicy greedy({});
  RandomSearch random;
  Rng rng(2);
  const EpisodeMetrics g = compute_metrics(run_episode(w, greedy, {}), ideal_path_lengths(w));
  const EpisodeMetrics r = compute_metrics(run_episode(w, random, {}, rng), ideal_path_lengths(w));
  EXPECT_GT(g.collisions.boxes(), 0);
  EXPECT_FALSE(g.success);
  EXPECT_EQ(r.collisions.boxes(), 0);
  EXPECT_TRUE(r.success);
}

TEST(Episode, DecentralizedRobotsSeeDecidedTeammates) {
  // Two robots that would meet head-on at the same point: decentralized search plans
  // robot 1 around robot 0's decided move, so no robot-robot collision happens.
  const World w = make_world({{Vec2(200, 250), Vec2(300, 250)}, {Vec2(232, 250), Vec2(100, 250)}});
  RandomSearch random;
  Rng rng(4);
  EpisodeOptions options;
  options.mode = PlanningMode::decentralized;
  const EpisodeMetrics m = compute_metrics(run_episode(w, random, options, rng), ideal_path_lengths(w));
  EXPECT_EQ(m.collisions.robot, 0);
  EXPECT_TRUE(m.success);
}

// Tracing is a bystander: the episode is the same bits with it, every sampled step
// problem is solved once by each solver, the own trace is the step's own count, and
// each trace is a best-so-far staircase within its budget.
TEST(Episode, TracingChangesNothingAndEverySolverSolvesEachSampledProblem) {
  ScenarioParams params = paper_problem(7);
  params.world.horizon = 30;
  const World w = seeded_world(params, 1, 7, 1);
  for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
    EpisodeOptions options;
    options.mode = mode;
    OptimizerPtr own = make_optimizer("hbmo-tabu", {});
    OptimizerPtr aco = make_optimizer("aco", {});
    OptimizerPtr pso = make_optimizer("pso", {});
    ConvergenceOptions c{7, 4, {{1, aco.get(), 11}, {2, pso.get(), 12}}, 99};
    Rng plain_rng(5);
    Rng traced_rng(5);
    const Recording plain = run_episode(w, *own, options, plain_rng);
    own = make_optimizer("hbmo-tabu", {});
    const Recording traced = run_episode(w, *own, options, traced_rng, &c);
    EXPECT_TRUE(same_frames(plain, traced));
    EXPECT_EQ(plain.evaluations, traced.evaluations);
    EXPECT_EQ(plain.screens, traced.screens);
    EXPECT_TRUE(plain.convergence.empty());
    std::map<std::pair<int, int>, std::vector<int>> solvers;  // (step, part) -> solvers
    for (const ConvergenceTrace& trace : traced.convergence) {
      EXPECT_EQ(trace.step % 7, 0);
      solvers[{trace.step, trace.part}].push_back(trace.solver);
      ASSERT_FALSE(trace.points.empty());
      const double budget = 80.0 * trace.dimension;
      for (std::size_t k = 1; k < trace.points.size(); ++k) {
        EXPECT_LT(trace.points[k - 1].evaluations + trace.points[k - 1].screens,
                  trace.points[k].evaluations + trace.points[k].screens);
        EXPECT_LE(trace.points[k].best_f, trace.points[k - 1].best_f);
      }
      EXPECT_LE(static_cast<double>(trace.points.back().evaluations + trace.points.back().screens), budget);
    }
    const int sampled = (traced.steps() - 1) / 7 + 1;
    std::map<int, std::size_t> own_evaluations;
    for (const ConvergenceTrace& trace : traced.convergence) {
      if (trace.solver == 4) own_evaluations[trace.step] += trace.points.back().evaluations;
    }
    EXPECT_EQ(static_cast<int>(own_evaluations.size()), sampled);
    for (const auto& [step, evaluations] : own_evaluations) {
      EXPECT_EQ(evaluations, traced.evaluations[static_cast<std::size_t>(step)]) << step;
    }
    for (const auto& [key, who] : solvers) EXPECT_EQ(who, (std::vector<int>{4, 1, 2})) << key.first;
    if (mode == PlanningMode::decentralized) {
      EXPECT_EQ(solvers.count({0, static_cast<int>(params.robots) - 1}), 1U);  // one problem per robot
    }
  }
}

}  // namespace
}  // namespace swarmbench
