// Measures every optimizer on the standard functions: the median, over seeds, of the
// best value found at a budget of 1000 evaluations per dimension. The test thresholds
// in tests/test_standard_functions.cpp come from this table, with margin.
//   build/release/bench/optimizer_targets [seeds]
#include <algorithm>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

using namespace swarmbench;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 21;
  fmt::print("{:<14} {:>10} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "function", "budget",
             "hbmo-tabu", "hbmo", "aco", "pso", "random", "(medians)");
  for (const char* fname : {"sphere", "rastrigin", "rosenbrock"}) {
    for (const int d : {2, 10, 30}) {
      const StandardFunction fn(standard_function_kind(fname), d);
      const auto budget = static_cast<std::size_t>(1000 * d);
      fmt::print("{:<14} {:>10}", fn.name(), budget);
      for (const char* algo : {"hbmo-tabu", "hbmo", "aco", "pso", "random"}) {
        std::vector<double> best;
        for (int s = 0; s < seeds; ++s) {
          OptimizerPtr opt = make_optimizer(algo);
          Evaluator ev(fn, budget);
          Rng rng(1000 + static_cast<std::uint64_t>(s));
          Eigen::MatrixXd warm(d, 1);
          for (Eigen::Index i = 0; i < d; ++i) warm(i, 0) = rng.uniform(fn.lower_bounds()(i), fn.upper_bounds()(i));
          opt->minimize(ev, warm, rng);
          best.push_back(ev.best_f());
        }
        std::nth_element(best.begin(), best.begin() + seeds / 2, best.end());
        fmt::print(" {:>12.4g}", best[static_cast<std::size_t>(seeds / 2)]);
      }
      fmt::print("\n");
    }
  }
}
