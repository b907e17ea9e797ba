// pagmo2's pso, gaco and bee_colony beside our pso, aco and hbmo-tabu on the same step
// problem, paper problem 25 walked 10 steps (25 robots, d = 25), at the same budget:
// each pagmo run's evaluation count (problem::get_fevals, its initial population
// included) is the budget our run gets. Both sides call the same culled F; pagmo's goes
// through a user-defined problem that wraps it. Run with
//   build/release/bench/pagmo_step   (scripts/bench makes the ratios)
#include <benchmark/benchmark.h>

#include <numbers>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "algorithms/registry.hpp"
#include "core/evaluator.hpp"
#include "scenarios/paper_problems.hpp"
#include "tests/reference/walked_step.hpp"

namespace swarmbench {
namespace {

constexpr unsigned population = 50;
constexpr unsigned generations = 39;  // 50 + 39 * 50 = 2000 = 80 evaluations per robot

const reference::WalkedStep& walked() {
  static const reference::WalkedStep walk = [] {
    reference::WalkedStep w(seeded_world(paper_problem(25), 1, 25, 1));
    for (int t = 0; t < 10; ++t) w.advance();
    return w;
  }();
  return walk;
}

// Our F as a pagmo user-defined problem.
struct StepUdp {
  const StepProblem* p = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& dv) const {
    Eigen::VectorXd f(1);
    p->evaluate(Eigen::Map<const Eigen::VectorXd>(dv.data(), static_cast<Eigen::Index>(dv.size())), f);
    return {f(0)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const auto d = static_cast<std::size_t>(p->dimension());
    return {pagmo::vector_double(d, -std::numbers::pi), pagmo::vector_double(d, std::numbers::pi)};
  }
};

pagmo::algorithm pagmo_algorithm(const std::string& name, unsigned seed) {
  if (name == "pso") return pagmo::algorithm{pagmo::pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed)};
  if (name == "gaco") return pagmo::algorithm{pagmo::gaco(generations, population, 1.0, 0.0, 0.01, 1u, 7u, 100000u, 100000u, 0.0, false, seed)};
  return pagmo::algorithm{pagmo::bee_colony(generations / 2, 20u, seed)};  // two evaluations per bee per generation
}

// One pagmo run on a freshly built step problem; returns its evaluation count.
std::size_t run_pagmo(const std::string& name, unsigned seed) {
  const StepProblem p = walked().problem(walked().active());
  pagmo::problem prob{StepUdp{&p}};
  pagmo::population pop{prob, population, seed};
  pop = pagmo_algorithm(name, seed).evolve(pop);
  benchmark::DoNotOptimize(pop.champion_f()[0]);
  return pop.get_problem().get_fevals();
}

void Pagmo(benchmark::State& state, const char* name) {
  unsigned seed = 1;
  std::size_t evaluations = 0;
  for (auto _ : state) evaluations = run_pagmo(name, seed++);
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

void Ours(benchmark::State& state, const char* ours, const char* theirs) {
  const std::size_t budget = run_pagmo(theirs, 1);
  OptimizerPtr opt = make_optimizer(ours);
  std::uint64_t seed = 1;
  std::size_t used = 0;
  for (auto _ : state) {
    const StepProblem p = walked().problem(walked().active());
    Evaluator ev(p, budget);
    Rng rng(seed++);
    opt->minimize(ev, Eigen::MatrixXd::Zero(p.dimension(), 2), rng);
    benchmark::DoNotOptimize(ev.best_f());
    used = ev.used();
  }
  state.counters["evaluations"] = static_cast<double>(used);
}

BENCHMARK_CAPTURE(Pagmo, pso, "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, pso, "pso", "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Pagmo, gaco, "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, aco, "aco", "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Pagmo, bee_colony, "bee_colony")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, hbmo_tabu, "hbmo-tabu", "bee_colony")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmbench

BENCHMARK_MAIN();
