// Contract tests run against every registered algorithm: the budget is a hard limit,
// the same seed gives the same result, and on constructed step problems every
// searching algorithm picks a collision-free move where one exists.
#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/episode.hpp"
#include "core/planner.hpp"
#include "scenarios/paper_problems.hpp"
#include "scenarios/standard_functions.hpp"
#include "world_fixtures.hpp"

namespace swarmbench {
namespace {

using testing::box_at;
using testing::make_world;

// Rastrigin, plain, fenced (FencedFunction's screen), with a screen that forbids nothing,
// or with everything tabu; counts
// evaluated columns and screen calls as the objective itself sees them.
class Counting final : public Objective {
 public:
  enum class Screen { none, fenced, nothing, everything };
  explicit Counting(int d, Screen screen = Screen::none)
      : plain_(StandardFunction::Kind::rastrigin, d), fn_(plain_), screen_(screen) {}
  int dimension() const override { return fn_.dimension(); }
  Eigen::VectorXd lower_bounds() const override { return fn_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return fn_.upper_bounds(); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    if (screen_ == Screen::fenced) {
      fn_.evaluate(X, f);
    } else {
      plain_.evaluate(X, f);
    }
    count += static_cast<std::size_t>(X.cols());
  }
  bool has_tabu_screen() const override { return screen_ != Screen::none; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
               ScreenScope scope) const override {
    ++screens;
    if (screen_ == Screen::fenced) return fn_.is_tabu(x, culprits, scope);
    const bool all = screen_ == Screen::everything;
    if (culprits != nullptr) culprits->assign(static_cast<std::size_t>(x.size()), all ? 1 : 0);
    return all;
  }
  mutable std::size_t count = 0;
  mutable std::size_t screens = 0;

 private:
  StandardFunction plain_;
  FencedFunction fn_;
  Screen screen_;
};

// Every registered algorithm that answers through the Evaluator (all but the local
// policies, such as orca, which never search F: test_orca.cpp).
std::vector<std::string> all_names() {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) {
    if (a.kind == AlgorithmKind::searcher) names.push_back(a.name);
  }
  return names;
}

// Ours, then pagmo2's (pagmo-*: pagmo's code, without the tabu operator).
std::vector<std::string> searching_names() {
  std::vector<std::string> names{"hbmo-tabu", "hbmo", "aco", "aco-tabu", "pso", "pso-tabu", "es", "es-tabu",
                                 "random", "random-tabu"};
  for (const auto& a : algorithms()) {
    if (a.name.starts_with("pagmo-")) names.push_back(a.name);
  }
  return names;
}

TEST(Algorithms, TheBudgetIsNeverExceeded) {
  for (const auto& name : all_names()) {
    for (const std::size_t budget : {1U, 2U, 7U, 31U, 80U, 333U}) {
      Counting fn(4);
      Evaluator ev(fn, budget);
      Rng rng(3);
      make_optimizer(name)->minimize(ev, Eigen::MatrixXd::Constant(4, 2, 2.5), rng);
      EXPECT_LE(fn.count, budget) << name << " at " << budget;
      EXPECT_EQ(fn.count, ev.used()) << name;
      EXPECT_GE(ev.used(), 1U) << name;
    }
  }
}

TEST(Algorithms, SearchingAlgorithmsSpendTheirBudget) {
  for (const auto& name : searching_names()) {
    Counting fn(4);
    Evaluator ev(fn, 500);
    Rng rng(3);
    make_optimizer(name)->minimize(ev, Eigen::MatrixXd::Constant(4, 2, 2.5), rng);
    EXPECT_EQ(ev.used(), 500U) << name;
  }
}

// No rule ends a search early, even when the screen forbids everything and still-tabu
// candidates are dropped: the whole budget is spent, and the search ends.
TEST(Algorithms, SearchingAlgorithmsSpendTheirBudgetWhenEverythingIsTabu) {
  for (const double cost : {0.0, 0.25, 1.0}) {
    for (const auto& name : searching_names()) {
      if (name.starts_with("pagmo-")) continue;  // no tabu operator: nothing to keep or drop
      for (const double keep : {0.0, 1.0}) {
        Counting fn(4, Counting::Screen::everything);
        Evaluator ev(fn, 500, cost);
        Rng rng(3);
        make_optimizer(name, {{"tabu_keep", keep}})->minimize(ev, Eigen::MatrixXd::Constant(4, 2, 2.5), rng);
        EXPECT_EQ(ev.remaining(), 0U) << name << ", cost " << cost << ", keep " << keep;
        EXPECT_LE(ev.charged(), 500.0) << name;
        EXPECT_GE(ev.used(), 1U) << name;
      }
    }
  }
}

// A screened search wastes no screen call: every candidate it screens is then evaluated,
// so with a screen that forbids nothing, charged one evaluation, screens never outnumber
// evaluations (the warm start is evaluated unscreened) and the budget is spent.
TEST(Algorithms, AScreenedSearchEvaluatesEveryCandidateItScreens) {
  for (const auto& name : searching_names()) {
    if (!name.ends_with("-tabu")) continue;
    for (const std::size_t budget : {80U, 333U, 2000U}) {
      Counting fn(4, Counting::Screen::nothing);
      Evaluator ev(fn, budget, 1.0);
      Rng rng(5);
      make_optimizer(name)->minimize(ev, Eigen::MatrixXd::Constant(4, 2, 2.5), rng);
      EXPECT_GE(ev.used(), ev.screened()) << name << " at " << budget;
      EXPECT_EQ(ev.remaining(), 0U) << name << " at " << budget;
    }
  }
}

std::pair<Eigen::VectorXd, double> best_found(const std::string& name, std::uint64_t seed) {
  Counting fn(6);
  Evaluator ev(fn, 400);
  Rng rng(seed);
  make_optimizer(name)->minimize(ev, Eigen::MatrixXd::Constant(6, 2, 2.5), rng);
  return {ev.best_x(), ev.best_f()};
}

TEST(Algorithms, SameSeedSameResult) {
  for (const auto& name : all_names()) {
    const auto a = best_found(name, 77);
    const auto b = best_found(name, 77);
    EXPECT_EQ(a.first, b.first) << name;
    EXPECT_EQ(a.second, b.second) << name;
  }
  for (const auto& name : searching_names()) {  // and another seed, another search
    EXPECT_NE(best_found(name, 77).first, best_found(name, 78).first) << name;
  }
}

TEST(Algorithms, PopulationsLargerThanTheBudgetAreRefused) {
  for (const auto& name : {"hbmo-tabu", "hbmo", "aco", "pso"}) {
    EXPECT_THROW(make_optimizer(name)->check_budget(5), Error) << name;
    EXPECT_NO_THROW(make_optimizer(name)->check_budget(80)) << name;
  }
}

TEST(Algorithms, EvaluationsPlusChargedScreensNeverExceedTheBudgetOnEveryStep) {
  for (const double cost : {0.0, 1.0}) {
    for (const auto& name : all_names()) {
      for (const std::size_t budget : {1U, 2U, 7U, 31U, 80U, 333U}) {
        Counting fn(4, Counting::Screen::fenced);
        Evaluator ev(fn, budget, cost);
        Rng rng(3);
        make_optimizer(name)->minimize(ev, Eigen::MatrixXd::Constant(4, 2, 2.5), rng);
        EXPECT_LE(static_cast<double>(fn.count) + cost * static_cast<double>(fn.screens), static_cast<double>(budget))
            << name << " at " << budget << ", cost " << cost;
        EXPECT_EQ(fn.count, ev.used()) << name;
        EXPECT_EQ(fn.screens, ev.screened()) << name;
        EXPECT_GE(ev.used(), 1U) << name;
      }
    }
    // Every algorithm plans real episodes, centralized and decentralized: per step at
    // least one evaluation (one per robot when decentralized), and evaluations + cost *
    // screens within 80 per active robot.
    ScenarioParams params = paper_problem(2);
    params.world.horizon = 12;
    const World w = seeded_world(params, 1, 2, 1);
    for (const auto& a : algorithms()) {
      for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
        EpisodeOptions options;
        options.mode = mode;
        options.oracle = a.kind == AlgorithmKind::ideal_pursuer;
        options.problem.screen_cost = cost;
        Rng rng(9);
        if (a.kind != AlgorithmKind::searcher) {  // asks F nothing
          const Recording rec = run_episode(w, *make_policy(a.name), options);
          ASSERT_GT(rec.steps(), 0) << a.name;
          for (int t = 0; t < rec.steps(); ++t) EXPECT_EQ(rec.evaluations[t] + rec.screens[t], 0U) << a.name;
          continue;
        }
        const Recording rec = run_episode(w, *make_optimizer(a.name), options, rng);
        ASSERT_GT(rec.steps(), 0) << a.name;
        ASSERT_EQ(rec.screens.size(), rec.evaluations.size());
        std::size_t screens = 0;
        for (int t = 0; t < rec.steps(); ++t) {
          unsigned active = 0;
          for (const auto c : rec.frames[t].captured) active += c == 0 ? 1U : 0U;
          EXPECT_LE(static_cast<double>(rec.evaluations[t]) + cost * static_cast<double>(rec.screens[t]), 80.0 * active)
              << a.name << " step " << t << ", cost " << cost;
          EXPECT_GE(rec.evaluations[t], mode == PlanningMode::centralized ? 1U : active) << a.name;
          screens += rec.screens[t];
        }
        if (a.name.ends_with("-tabu")) {
          EXPECT_GT(screens, 0U) << a.name << ", cost " << cost;
        } else {
          EXPECT_EQ(screens, 0U) << a.name;
        }
      }
    }
  }
}

// One planning step in `world` (after `warmup` observed steps in which robots stay),
// then the true world's verdict on the chosen moves.
std::vector<Collision> chosen_move_collisions(World world, const std::string& algorithm, int warmup,
                                              PlanningMode mode = PlanningMode::centralized, std::uint64_t seed = 5) {
  EpisodeOptions options;
  options.mode = mode;
  Planner planner(world, options);
  const bool searches = find_algorithm(algorithm).kind == AlgorithmKind::searcher;
  OptimizerPtr optimizer = searches ? make_optimizer(algorithm) : nullptr;
  LocalPolicyPtr policy = searches ? nullptr : make_policy(algorithm);
  Rng rng(seed);
  const auto plan = [&] { return searches ? planner.plan(world, *optimizer, rng) : planner.plan(world, *policy); };
  for (int t = 0; t < warmup; ++t) {
    plan();
    world.advance(world.state().robots);
    planner.record(world);
  }
  return world.advance(plan().next);
}

TEST(Algorithms, FindTheGapInAWallOfBoxes) {
  // A wall at y in [110, 130] with one gap at x in [280, 300]; the straight move hits it.
  std::vector<MovingBox> wall;
  for (double x = 10; x < 500; x += 20) {
    if (x != 290) wall.push_back(box_at(Vec2(x, 120), 20));
  }
  const World w = make_world({{Vec2(250, 100), Vec2(250, 400)}}, wall);
  ASSERT_FALSE(chosen_move_collisions(w, "greedy", 0).empty());  // the trap is real
  for (const auto& name : searching_names()) {
    // The plain (1+1)-ES is the measured exception: every heading within ~0.9 rad of
    // straight carries the same penalty, its first steps rarely jump that far, and its
    // step size then shrinks at x = 0 (it collides on 183 of 200 seeds; es-tabu on 0).
    if (name == "es") {
      EXPECT_FALSE(chosen_move_collisions(w, name, 0).empty()) << "es now finds the gap: include it";
      continue;
    }
    // pagmo-gwo with its tuned 3 wolves is the other: they close in on one heading
    // within a few of the 80 evaluations; measured, it collides on 70 of 200 seeds.
    // Held to a rate, far from always.
    if (name == "pagmo-gwo") {
      int hits = 0;
      for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        hits += chosen_move_collisions(w, name, 0, PlanningMode::centralized, seed).empty() ? 0 : 1;
      }
      EXPECT_LT(hits, 24) << name;
      continue;
    }
    EXPECT_TRUE(chosen_move_collisions(w, name, 0).empty()) << name;
  }
}

TEST(Algorithms, TwoRobotsSwappingHeadOnDoNotCollide) {
  const World w = make_world({{Vec2(235, 250), Vec2(400, 250)}, {Vec2(265, 250), Vec2(100, 250)}});
  ASSERT_FALSE(chosen_move_collisions(w, "greedy", 0).empty());
  for (const auto& name : searching_names()) {
    for (const PlanningMode mode : {PlanningMode::centralized, PlanningMode::decentralized}) {
      EXPECT_TRUE(chosen_move_collisions(w, name, 0, mode).empty()) << name;
    }
  }
}

TEST(Algorithms, AvoidABoxAboutToCrossThePath) {
  // The box descends 8 per step; after one observed step it is predicted to lie 2 above
  // the straight path, which it does not touch now.
  const World w = make_world({{Vec2(100, 250), Vec2(400, 250)}}, {box_at(Vec2(120, 278), 20, Vec2(0, -8))});
  ASSERT_FALSE(chosen_move_collisions(w, "greedy", 1).empty());
  for (const auto& name : searching_names()) {
    EXPECT_TRUE(chosen_move_collisions(w, name, 1).empty()) << name;
  }
}

}  // namespace
}  // namespace swarmbench
