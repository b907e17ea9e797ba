// Measures every searching optimizer on the standard functions, plain and fenced (with a
// tabu screen): the median, over seeds, of the best value found at a budget of 1000
// evaluations per dimension, each screen call charged `screen_cost` evaluations. The
// thresholds in tests/test_optimizer_quality.cpp come from this table, with margin.
//   build/release/bench/optimizer_targets [seeds = 21] [screen_cost = 1]
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

using namespace swarmbench;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 21;
  const double screen_cost = argc > 2 ? std::atof(argv[2]) : 1.0;
  const std::vector<const char*> algos{"hbmo-tabu", "hbmo", "aco", "aco-tabu", "pso", "pso-tabu",
                                       "es",        "es-tabu", "random", "random-tabu"};
  fmt::print("medians over {} seeds; screen_cost {}\n{:<20} {:>7}", seeds, screen_cost, "function", "budget");
  for (const char* a : algos) fmt::print(" {:>11}", a);
  fmt::print("\n");
  for (const bool fenced : {false, true}) {
    for (const char* fname : {"sphere", "rastrigin", "rosenbrock"}) {
      for (const int d : {2, 10, 30}) {
        const StandardFunction base(standard_function_kind(fname), d);
        std::unique_ptr<Objective> fn;
        if (fenced) {
          fn = std::make_unique<FencedFunction>(base);
        } else {
          fn = std::make_unique<StandardFunction>(base);
        }
        const auto budget = static_cast<std::size_t>(1000 * d);
        fmt::print("{:<20} {:>7}", fenced ? base.name() + "-fenced" : base.name(), budget);
        for (const char* algo : algos) {
          std::vector<double> best;
          for (int s = 0; s < seeds; ++s) {
            OptimizerPtr opt = make_optimizer(algo);
            Evaluator ev(*fn, budget, screen_cost);
            Rng rng(1000 + static_cast<std::uint64_t>(s));
            Eigen::MatrixXd warm(d, 1);
            for (Eigen::Index i = 0; i < d; ++i) warm(i, 0) = rng.uniform(fn->lower_bounds()(i), fn->upper_bounds()(i));
            opt->minimize(ev, warm, rng);
            best.push_back(ev.best_f());
          }
          std::nth_element(best.begin(), best.begin() + seeds / 2, best.end());
          fmt::print(" {:>11.4g}", best[static_cast<std::size_t>(seeds / 2)]);
        }
        fmt::print("\n");
      }
    }
  }
}
