// Acceptance of the optimizers on standard functions: at 1000 evaluations per dimension,
// the median best over 21 seeds reaches a stated target, and beats random search at
// the same budget by at least a factor of 2 (where random's median is above 1e-9).
// Targets are the medians measured by bench/optimizer_targets (BENCHMARKS.md) with a
// margin of about 1.5x on the rugged functions and many orders of magnitude on the
// sphere; the seeds are fixed, so the test cannot flake, and the margin keeps it
// honest across compilers.
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

using Kind = StandardFunction::Kind;

double median_best(const std::string& algorithm, const StandardFunction& fn, std::size_t budget) {
  std::vector<double> best;
  for (int s = 0; s < 21; ++s) {
    OptimizerPtr opt = make_optimizer(algorithm);
    Evaluator ev(fn, budget);
    Rng rng(1000 + static_cast<std::uint64_t>(s));
    Eigen::MatrixXd warm(fn.dimension(), 1);
    for (Eigen::Index i = 0; i < fn.dimension(); ++i) {
      warm(i, 0) = rng.uniform(fn.lower_bounds()(i), fn.upper_bounds()(i));
    }
    opt->minimize(ev, warm, rng);
    EXPECT_LE(ev.used(), budget);
    best.push_back(ev.best_f());
  }
  std::nth_element(best.begin(), best.begin() + 10, best.end());
  return best[10];
}

struct Target {
  Kind kind;
  int dimension;
  double hbmo;  // hbmo and hbmo-tabu (identical without a tabu screen)
  double aco;
  double pso;
};

// Measured medians (BENCHMARKS.md), for reference:
//   sphere-2/10/30: all <= 1e-9; rastrigin-2: <= 2e-5
//   rastrigin-10: hbmo 25.9, aco 8.96, pso 5.97;  rastrigin-30: 86.6, 43.8, 57.7
//   rosenbrock-2: 0.018, 3e-5, 7e-4;  rosenbrock-10: 7.71, 4.68, 5.25;  rosenbrock-30: 71.0, 24.1, 25.9
const std::vector<Target> targets{
    {Kind::sphere, 2, 1e-6, 1e-6, 1e-6},
    {Kind::sphere, 10, 1e-6, 1e-6, 1e-6},
    {Kind::sphere, 30, 1e-6, 1e-6, 1e-6},
    {Kind::rastrigin, 2, 1e-2, 1e-2, 1e-2},
    {Kind::rastrigin, 10, 40, 14, 10},
    {Kind::rastrigin, 30, 130, 66, 87},
    {Kind::rosenbrock, 2, 0.05, 1e-3, 5e-3},
    {Kind::rosenbrock, 10, 12, 8, 8},
    {Kind::rosenbrock, 30, 110, 40, 40},
};

void PrintTo(const Target& t, std::ostream* os) {
  *os << StandardFunction(t.kind, t.dimension).name();
}

class OptimizerQuality : public ::testing::TestWithParam<Target> {};

TEST_P(OptimizerQuality, ReachesTargetAndBeatsRandom) {
  const Target& t = GetParam();
  const StandardFunction fn(t.kind, t.dimension);
  const auto budget = static_cast<std::size_t>(1000 * t.dimension);
  const double random = median_best("random", fn, budget);
  for (const auto& [name, target] : {std::pair{"hbmo-tabu", t.hbmo}, std::pair{"hbmo", t.hbmo},
                                     std::pair{"aco", t.aco}, std::pair{"pso", t.pso}}) {
    const double m = median_best(name, fn, budget);
    EXPECT_LE(m, target) << name << " on " << fn.name();
    if (random > 1e-9) {
      EXPECT_LE(m, 0.5 * random) << name << " vs random on " << fn.name();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(StandardFunctions, OptimizerQuality, ::testing::ValuesIn(targets),
                         [](const auto& param_info) {
                           std::string n = StandardFunction(param_info.param.kind, param_info.param.dimension).name();
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace swarmbench
