// Our pso and aco against a trusted reference, pagmo2 (Debian's libpagmo-dev), on
// pagmo's own Rastrigin-10 and Rosenbrock-10 at equal evaluation budgets: pso against
// pagmo's pso (its canonical constriction variant 5, lbest ring of 4, the same
// coefficients; ours with synchronous = 0, pagmo's one-particle-at-a-time schedule,
// and our batch default shown beside it), aco (ACO_R) against pagmo's gaco. Each pagmo run's evaluation count
// (problem::get_fevals) is the budget our run gets. Passes when our median best over
// 25 seeds is at most 1.10 times pagmo's. Registered as a test; run by hand with
//   build/release/bench/pagmo_comparison [seeds]
#include <algorithm>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/rastrigin.hpp>
#include <pagmo/problems/rosenbrock.hpp>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/standard_functions.hpp"

using namespace swarmbench;

namespace {

constexpr unsigned dimension = 10;
constexpr unsigned pso_particles = 20;
constexpr unsigned pso_generations = 499;   // 20 + 499 * 20 = 10000 evaluations
constexpr unsigned gaco_population = 63;    // gaco's kernel size; population >= kernel
constexpr unsigned gaco_generations = 158;  // about 10000 evaluations

struct Run {
  double best;
  std::size_t evaluations;
};

template <typename Problem>
Run run_pagmo(const Problem& p, const std::string& algo, unsigned seed) {
  pagmo::problem prob{p};
  if (algo == "pso") {
    pagmo::population pop{prob, pso_particles, seed};
    pop = pagmo::algorithm{pagmo::pso(pso_generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)}.evolve(pop);
    return {pop.champion_f()[0], pop.get_problem().get_fevals()};
  }
  pagmo::population pop{prob, gaco_population, seed};
  pop = pagmo::algorithm{pagmo::gaco(gaco_generations, 63u, 1.0, 0.0, 0.01, 1u, 7u, 100000u, 100000u, 0.0, false, seed)}
            .evolve(pop);
  return {pop.champion_f()[0], pop.get_problem().get_fevals()};
}

double run_ours(const StandardFunction& fn, const std::string& algo, const ParamValues& params,
                std::size_t budget, unsigned seed) {
  OptimizerPtr opt = make_optimizer(algo, params);
  Evaluator ev(fn, budget);
  Rng rng(seed);
  opt->minimize(ev, Eigen::MatrixXd(fn.dimension(), 0), rng);
  return ev.best_f();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 101;
  const int first = argc > 2 ? std::atoi(argv[2]) : 0;  // seed offset, to see the spread of blocks
  bool ok = true;
  fmt::print("{:<14} {:<10} {:<6} {:>8} {:>14} {:>14} {:>8}  verdict (ours <= 1.10 x pagmo)\n", "function",
             "ours", "pagmo", "budget", "ours median", "pagmo median", "ratio");
  for (const auto kind : {StandardFunction::Kind::rastrigin, StandardFunction::Kind::rosenbrock}) {
    const StandardFunction fn(kind, dimension);
    struct Pairing {
      const char* ours;
      ParamValues params;
      const char* label;
      const char* theirs;
      bool gating;
    };
    // pagmo's pso moves and evaluates one particle at a time: the gating comparison uses
    // the same schedule; our batch-synchronous default is shown beside it. Our settings
    // are pinned to pagmo's (vmax 0.5, 20 particles, a ring of 2 on each side) and to the
    // ACO_R textbook ones (archive 30, q 0.1),
    // so defaults tuned for the robot problem do not change this comparison.
    const ParamValues pso_like{{"vmax", 0.5}, {"particles", pso_particles}, {"neighbours", 2}};
    ParamValues pso_async = pso_like;
    pso_async["synchronous"] = 0;
    const std::vector<Pairing> pairings{{"pso", pso_async, "pso/async", "pso", true},
                                        {"pso", pso_like, "pso/sync", "pso", false},
                                        {"aco", {{"archive", 30}, {"q", 0.1}}, "aco", "gaco", true}};
    for (const auto& [ours, params, label, theirs, gating] : pairings) {
      std::vector<double> mine;
      std::vector<double> reference;
      std::size_t budget = 0;
      for (int s = 0; s < seeds; ++s) {
        const auto seed = static_cast<unsigned>(7919 * (first + s + 1));
        const Run r = kind == StandardFunction::Kind::rastrigin
                          ? run_pagmo(pagmo::rastrigin(dimension), ours, seed)
                          : run_pagmo(pagmo::rosenbrock(dimension), ours, seed);
        reference.push_back(r.best);
        budget = r.evaluations;
        mine.push_back(run_ours(fn, ours, params, r.evaluations, seed));
      }
      const double m = median(mine);
      const double p = median(reference);
      const bool pass = m <= 1.10 * p;
      ok = ok && (pass || !gating);
      fmt::print("{:<14} {:<10} {:<6} {:>8} {:>14.6g} {:>14.6g} {:>8.3f}  {}\n", fn.name(), label, theirs,
                 budget, m, p, p > 0 ? m / p : 0.0, gating ? (pass ? "pass" : "FAIL") : "(shown only)");
    }
  }
  fmt::print("{}\n", ok ? "pagmo comparison: all within 10% or better" : "pagmo comparison: FAILED");
  return ok ? 0 : 1;
}
