// The progress ETA counts time, not tasks (experiments/progress.hpp).
#include "experiments/progress.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "experiments/spec.hpp"

namespace swarmbench {
namespace {

TEST(Progress, EtaIsTheRemainingTasksAtTheirClassesMeasuredSeconds) {
  // Two threads (4 task seconds in 2 s of wall clock); small tasks take 1 s, large 3 s.
  // Left: 2 small and 4 large = 14 task seconds = 7 s. Counting tasks would say 3 s.
  std::vector<SizeClass> c{{1.0, 2, 1, 1.0}, {9.0, 4, 1, 3.0}};
  EXPECT_DOUBLE_EQ(eta_seconds(c, 2.0), 7.0);
  // A class not seen yet, with one class done, costs its weight at that class's seconds
  // per weight: with only small tasks done, a large one is expected to take 9 s.
  c[1].done = 0;
  c[1].seconds = 0.0;
  EXPECT_DOUBLE_EQ(eta_seconds(c, 1.0), 2 * 1.0 + 4 * 9.0);
  // With two classes done, the growth is fitted: 1 s at weight 1, 8 s at weight 4 is
  // seconds ~ weight^1.5, so weight 9 is expected at 8 x (9/4)^1.5 = 27 s, scaled from
  // the nearest class (4) by log weight.
  const std::vector<SizeClass> three{{1.0, 0, 2, 2.0}, {4.0, 0, 1, 8.0}, {9.0, 1, 0, 0.0}};
  EXPECT_NEAR(eta_seconds(three, 10.0), 27.0, 1e-12);
  // A fitted exponent is kept within [0, 2].
  const std::vector<SizeClass> steep{{1.0, 0, 1, 1.0}, {2.0, 0, 1, 64.0}, {4.0, 1, 0, 0.0}};
  EXPECT_NEAR(eta_seconds(steep, 65.0), 64.0 * 4.0, 1e-9);
  // Nothing done, or everything: no rate, or nothing left.
  EXPECT_TRUE(std::isinf(eta_seconds({{1.0, 3, 0, 0.0}}, 5.0)));
  EXPECT_DOUBLE_EQ(eta_seconds({{1.0, 0, 3, 3.0}}, 5.0), 0.0);
}

TEST(Progress, TaskWeightsGrowWithRobotsSquaredBudgetAndHorizon) {
  const ExperimentSpec fig7 = shipped_spec("fig7");  // n = 5 .. 25, three algorithms
  const std::vector<double> w = task_weights(fig7);
  ASSERT_EQ(w.size(), fig7.task_count());
  EXPECT_DOUBLE_EQ(w.back() / w.front(), 25.0);  // (25 / 5)^2
  for (std::size_t id = 0; id < w.size(); ++id) {
    const Condition c = fig7.condition(fig7.task(id).condition);
    EXPECT_DOUBLE_EQ(w[id], double(c.scenario.robots) * c.scenario.robots * c.episode.problem.budget_per_robot *
                                c.scenario.world.horizon);
  }
}

}  // namespace
}  // namespace swarmbench
