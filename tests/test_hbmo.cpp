#include "algorithms/hbmo.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

TEST(Hbmo, MatingProbabilityIsEquationFive) {
  EXPECT_DOUBLE_EQ(hbmo::mating_probability(3.0, 1.0, 2.0), std::exp(-1.0));
  EXPECT_DOUBLE_EQ(hbmo::mating_probability(1.0, 3.0, 2.0), std::exp(-1.0));  // |D(f)|
  EXPECT_DOUBLE_EQ(hbmo::mating_probability(5.0, 5.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(hbmo::mating_probability(10.0, 0.0, 4.0), std::exp(-2.5));
  // A faster queen accepts more; a worse drone is accepted less.
  EXPECT_GT(hbmo::mating_probability(3.0, 1.0, 4.0), hbmo::mating_probability(3.0, 1.0, 2.0));
  EXPECT_LT(hbmo::mating_probability(9.0, 1.0, 2.0), hbmo::mating_probability(3.0, 1.0, 2.0));
}

TEST(Hbmo, SpeedAndEnergyDecayByEquationSix) {
  hbmo::Flight f{8.0, 0.75};
  for (int k = 0; k < 3; ++k) f.transition(0.5, 0.9);
  EXPECT_DOUBLE_EQ(f.speed, 8.0 * 0.5 * 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(f.energy, 0.75 * 0.9 * 0.9 * 0.9);
}

TEST(Hbmo, SpermathecaNeverExceedsItsCapacity) {
  hbmo::Spermatheca s(3);
  int stored = 0;
  for (int i = 0; i < 10; ++i) stored += s.store(Eigen::VectorXd::Constant(2, i)) ? 1 : 0;
  EXPECT_EQ(stored, 3);
  EXPECT_EQ(s.sperm().size(), 3U);
  EXPECT_TRUE(s.full());
  EXPECT_EQ(s.sperm()[2](0), 2.0);  // the first three kept
}

TEST(Hbmo, ABetterBroodAlwaysReplacesTheQueen) {
  hbmo::Member queen{Eigen::VectorXd::Zero(1), 5.0};
  EXPECT_FALSE(hbmo::offer_to_queen(queen, {Eigen::VectorXd::Ones(1), 5.0}));  // equal: no
  EXPECT_FALSE(hbmo::offer_to_queen(queen, {Eigen::VectorXd::Ones(1), 7.0}));
  EXPECT_EQ(queen.f, 5.0);
  EXPECT_TRUE(hbmo::offer_to_queen(queen, {Eigen::VectorXd::Ones(1), 4.0}));
  EXPECT_EQ(queen.f, 4.0);
  EXPECT_EQ(queen.x(0), 1.0);
}

TEST(Hbmo, TheFinalQueenIsTheBestEverEvaluated) {
  // Every improvement, by a brood or a worker, must reach the queen.
  const StandardFunction fn(StandardFunction::Kind::rastrigin, 5);
  for (const char* name : {"hbmo", "hbmo-tabu"}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      auto opt = make_optimizer(name);
      Evaluator ev(fn, 3000);
      Rng rng(seed);
      opt->minimize(ev, Eigen::MatrixXd::Constant(5, 1, 3.0), rng);
      const auto& h = dynamic_cast<const HbmoOptimizer&>(*opt);
      EXPECT_EQ(h.queen().f, ev.best_f()) << name << " seed " << seed;
    }
  }
}

TEST(Hbmo, SpermathecaLargerThanTheBudgetAllowsIsRefused) {
  auto opt = make_optimizer("hbmo-tabu", {{"spermatheca", 70}});
  try {
    opt->check_budget(80);
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hbmo-tabu.spermatheca: 70"), std::string::npos) << m;
    EXPECT_NE(m.find("allowed [1, 60]"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(make_optimizer("hbmo-tabu", {{"spermatheca", 60}})->check_budget(80));
}

}  // namespace
}  // namespace swarmbench
