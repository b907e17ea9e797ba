// Acceptance of the optimizers on standard functions, plain and fenced (a hard
// constraint with a tabu screen, FencedFunction): at 1000 evaluations per dimension,
// each screen call charged one evaluation (the default, equal accounting), the median
// best over 21 seeds reaches a stated target; on the plain functions of dimension 10 and
// 30 hbmo, aco and pso also beat random search at the same budget by at least a factor
// of 2 (in two dimensions 2000 random samples are a strong baseline). Targets are the
// medians measured by bench/optimizer_targets at numerics 2 (BENCHMARKS.md) times 1.5,
// rounded up to two digits, and at least 1e-6; the seeds are
// fixed, so the test cannot flake, and the margin keeps it honest across compilers.
// On a plain function a -tabu searcher is its plain self (no screen to ask), so only
// the fenced functions list both; there hbmo-tabu and hbmo have targets of their own.
#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

using Kind = StandardFunction::Kind;

double median_best(const std::string& algorithm, const Objective& fn, std::size_t budget) {
  std::vector<double> best;
  for (int s = 0; s < 21; ++s) {
    OptimizerPtr opt = make_optimizer(algorithm);
    Evaluator ev(fn, budget, 1.0);
    Rng rng(1000 + static_cast<std::uint64_t>(s));
    Eigen::MatrixXd warm(fn.dimension(), 1);
    for (Eigen::Index i = 0; i < fn.dimension(); ++i) {
      warm(i, 0) = rng.uniform(fn.lower_bounds()(i), fn.upper_bounds()(i));
    }
    opt->minimize(ev, warm, rng);
    EXPECT_LE(ev.charged(), static_cast<double>(budget));
    best.push_back(ev.best_f());
  }
  std::nth_element(best.begin(), best.begin() + 10, best.end());
  return best[10];
}

struct Target {
  Kind kind;
  int dimension;
  bool fenced;
  std::map<std::string, double> targets;  // algorithm -> target median
};

// Measured medians: BENCHMARKS.md, "Optimizers on standard functions".
const std::vector<Target> targets{
    {Kind::sphere, 2, false, {{"hbmo", 1e-06}, {"aco", 1e-06}, {"pso", 1e-06}, {"es", 1e-06}}},
    {Kind::sphere, 10, false, {{"hbmo", 1e-06}, {"aco", 1e-06}, {"pso", 1e-06}, {"es", 1e-06}}},
    {Kind::sphere, 30, false, {{"hbmo", 1e-06}, {"aco", 1e-06}, {"pso", 1e-06}, {"es", 1e-06}}},
    {Kind::rastrigin, 2, false, {{"hbmo", 1e-06}, {"aco", 1e-06}, {"pso", 0.00032}, {"es", 6.0}}},
    {Kind::rastrigin, 10, false, {{"hbmo", 30.0}, {"aco", 11.0}, {"pso", 12.0}, {"es", 93.0}}},
    {Kind::rastrigin, 30, false, {{"hbmo", 130.0}, {"aco", 63.0}, {"pso", 47.0}, {"es", 310.0}}},
    {Kind::rosenbrock, 2, false, {{"hbmo", 0.037}, {"aco", 9.4e-06}, {"pso", 0.00027}, {"es", 0.035}}},
    {Kind::rosenbrock, 10, false, {{"hbmo", 9.3}, {"aco", 6.8}, {"pso", 7.7}, {"es", 3.7}}},
    {Kind::rosenbrock, 30, false, {{"hbmo", 120.0}, {"aco", 36.0}, {"pso", 38.0}, {"es", 29.0}}},
    {Kind::sphere, 2, true, {{"hbmo-tabu", 1e-06}, {"hbmo", 1e-06}, {"aco", 1e-06}, {"aco-tabu", 1e-06}, {"pso", 1.3e-06}, {"pso-tabu", 0.0098}, {"es", 4.7}, {"es-tabu", 1e-06}}},
    {Kind::sphere, 10, true, {{"hbmo-tabu", 1e-06}, {"hbmo", 74.0}, {"aco", 78.0}, {"aco-tabu", 8.7}, {"pso", 5.3}, {"pso-tabu", 26.0}, {"es", 130.0}, {"es-tabu", 1e-06}}},
    {Kind::sphere, 30, true, {{"hbmo-tabu", 1e-06}, {"hbmo", 280.0}, {"aco", 67000.0}, {"aco-tabu", 120.0}, {"pso", 110.0}, {"pso-tabu", 190.0}, {"es", 370.0}, {"es-tabu", 1e-06}}},
    {Kind::rastrigin, 2, true, {{"hbmo-tabu", 1.3}, {"hbmo", 1.5}, {"aco", 1e-06}, {"aco-tabu", 0.27}, {"pso", 0.00057}, {"pso-tabu", 1.8}, {"es", 12.0}, {"es-tabu", 1.5}}},
    {Kind::rastrigin, 10, true, {{"hbmo-tabu", 17.0}, {"hbmo", 80.0}, {"aco", 130.0}, {"aco-tabu", 48.0}, {"pso", 29.0}, {"pso-tabu", 69.0}, {"es", 140.0}, {"es-tabu", 35.0}}},
    {Kind::rastrigin, 30, true, {{"hbmo-tabu", 93.0}, {"hbmo", 300.0}, {"aco", 67000.0}, {"aco-tabu", 280.0}, {"pso", 140.0}, {"pso-tabu", 330.0}, {"es", 400.0}, {"es-tabu", 160.0}}},
    {Kind::rosenbrock, 2, true, {{"hbmo-tabu", 0.008}, {"hbmo", 0.85}, {"aco", 0.0042}, {"aco-tabu", 0.26}, {"pso", 0.00098}, {"pso-tabu", 1.7}, {"es", 16.0}, {"es-tabu", 5.3}}},
    {Kind::rosenbrock, 10, true, {{"hbmo-tabu", 160.0}, {"hbmo", 12000.0}, {"aco", 1700.0}, {"aco-tabu", 3800.0}, {"pso", 860.0}, {"pso-tabu", 26000.0}, {"es", 17000.0}, {"es-tabu", 160.0}}},
    {Kind::rosenbrock, 30, true, {{"hbmo-tabu", 470.0}, {"hbmo", 130000.0}, {"aco", 35000.0}, {"aco-tabu", 400000.0}, {"pso", 35000.0}, {"pso-tabu", 690000.0}, {"es", 160000.0}, {"es-tabu", 440.0}}},
};

std::string name_of(const Target& t) {
  const StandardFunction base(t.kind, t.dimension);
  return t.fenced ? FencedFunction(base).name() : base.name();
}

void PrintTo(const Target& t, std::ostream* os) { *os << name_of(t); }

class OptimizerQuality : public ::testing::TestWithParam<Target> {};

TEST_P(OptimizerQuality, ReachesTargetAndBeatsRandom) {
  const Target& t = GetParam();
  const StandardFunction base(t.kind, t.dimension);
  std::unique_ptr<Objective> fn;
  if (t.fenced) {
    fn = std::make_unique<FencedFunction>(base);
  } else {
    fn = std::make_unique<StandardFunction>(base);
  }
  const auto budget = static_cast<std::size_t>(1000 * t.dimension);
  const double random = t.fenced ? 0.0 : median_best("random", *fn, budget);
  for (const auto& [name, target] : t.targets) {
    const double m = median_best(name, *fn, budget);
    EXPECT_LE(m, target) << name << " on " << name_of(t);
    if (!t.fenced && name != "es" && t.dimension >= 10 && random > 1e-9) {
      EXPECT_LE(m, 0.5 * random) << name << " vs random on " << name_of(t);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(StandardFunctions, OptimizerQuality, ::testing::ValuesIn(targets),
                         [](const auto& param_info) {
                           std::string n = name_of(param_info.param);
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace swarmbench
