// The progress ETA weighs tasks by their size (experiments/progress.hpp, task_weights).
#include "experiments/progress.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "experiments/spec.hpp"

namespace swarmbench {
namespace {

TEST(Progress, EtaIsTheRemainingWeightAtTheRateSoFar) {
  // Tasks whose time is their weight: 1, 1, 4, 4, 9, 9 seconds. After the first three
  // (6 s), 22 s are left; counting tasks would say 6 s.
  const std::vector<double> w{1, 1, 4, 4, 9, 9};
  EXPECT_DOUBLE_EQ(eta_seconds(1 + 1 + 4, 28, 6.0), 4 + 9 + 9);
  EXPECT_DOUBLE_EQ(eta_seconds(28, 28, 28.0), 0.0);
  EXPECT_TRUE(std::isinf(eta_seconds(0, 28, 3.0)));  // nothing done yet: no rate
  // Every prefix of such a run gets the ETA exactly, whatever the weights' order.
  double done = 0, elapsed = 0;
  for (std::size_t i = w.size(); i-- > 1;) {
    done += w[i];
    elapsed += w[i];
    EXPECT_DOUBLE_EQ(eta_seconds(done, 28, elapsed), 28 - elapsed) << i;
  }
}

TEST(Progress, TaskWeightsGrowWithRobotsSquaredBudgetAndHorizon) {
  const ExperimentSpec fig7 = shipped_spec("fig7");  // n = 5 .. 25, three algorithms
  const std::vector<double> w = task_weights(fig7);
  ASSERT_EQ(w.size(), fig7.task_count());
  const double first = w.front();
  const double last = w.back();
  EXPECT_DOUBLE_EQ(last / first, 25.0);  // (25 / 5)^2
  for (std::size_t id = 0; id < w.size(); ++id) {
    const Condition c = fig7.condition(fig7.task(id).condition);
    EXPECT_DOUBLE_EQ(w[id], double(c.scenario.robots) * c.scenario.robots * c.episode.problem.budget_per_robot *
                                c.scenario.world.horizon);
  }
}

}  // namespace
}  // namespace swarmbench
