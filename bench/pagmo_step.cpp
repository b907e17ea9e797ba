// pagmo2's pso, gaco and bee_colony beside our pso, aco and hbmo-tabu on the same step
// problem, paper problem 25 walked 10 steps (25 robots, d = 25), at the same budget:
// each pagmo run's evaluation count (problem::get_fevals, its initial population
// included) is the budget our run gets. Both sides call the same culled F; pagmo's goes
// through a user-defined problem that wraps it. Run with
//   build/release/bench/pagmo_step   (scripts/bench makes the ratios)
// The *Overhead benchmarks time each side's own work per question: a run's time minus
// the time of its calls to F (and the screen) replayed alone, over those calls (a screen
// call is charged as an evaluation, so hbmo-tabu's questions fill the same budget).
#include <benchmark/benchmark.h>

#include <chrono>
#include <numbers>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "algorithms/registry.hpp"
#include "bench/recorder.hpp"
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

// Our F as a pagmo user-defined problem; with `asked`, it keeps every candidate.
struct StepUdp {
  const StepProblem* p = nullptr;
  std::vector<Eigen::VectorXd>* asked = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& dv) const {
    Eigen::VectorXd f(1);
    const Eigen::Map<const Eigen::VectorXd> x(dv.data(), static_cast<Eigen::Index>(dv.size()));
    if (asked != nullptr) asked->emplace_back(x);
    p->evaluate(x, f);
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
std::size_t run_pagmo(const std::string& name, unsigned seed, std::vector<Eigen::VectorXd>* asked = nullptr) {
  const StepProblem p = walked().problem(walked().active(), {}, bench_numerics);
  pagmo::problem prob{StepUdp{&p, asked}};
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
    const StepProblem p = walked().problem(walked().active(), {}, bench_numerics);
    Evaluator ev(p, budget);
    Rng rng(seed++, bench_numerics);
    opt->minimize(ev, Eigen::MatrixXd::Zero(p.dimension(), 2), rng);
    benchmark::DoNotOptimize(ev.best_f());
    used = ev.used();
  }
  state.counters["evaluations"] = static_cast<double>(used);
}

using bench_clock = std::chrono::steady_clock;
double since(bench_clock::time_point t0) { return std::chrono::duration<double>(bench_clock::now() - t0).count(); }

// pagmo's own time per evaluation: a run, then the same run again recorded (untimed),
// and its F calls replayed one by one, as pagmo asked them.
void PagmoOverhead(benchmark::State& state, const char* name) {
  unsigned seed = 1;
  double run_s = 0.0;
  double calls_s = 0.0;
  double evaluations = 0.0;
  for (auto _ : state) {
    const auto t0 = bench_clock::now();
    evaluations += static_cast<double>(run_pagmo(name, seed));
    run_s += since(t0);
    state.PauseTiming();
    std::vector<Eigen::VectorXd> asked;
    run_pagmo(name, seed++, &asked);
    state.ResumeTiming();
    const auto t1 = bench_clock::now();
    const StepProblem p = walked().problem(walked().active(), {}, bench_numerics);
    Eigen::VectorXd f(1);
    for (const Eigen::VectorXd& x : asked) p.evaluate(x, f);
    benchmark::DoNotOptimize(f.data());
    calls_s += since(t1);
  }
  state.counters["overhead_ns_per_call"] = 1e9 * (run_s - calls_s) / evaluations;
}

// One run of ours at `budget` through `objective` (a step problem, or a Recorder of one);
// the questions it asked: evaluations of F and screen calls (each charged one).
std::size_t run_ours(Optimizer& opt, std::size_t budget, std::uint64_t seed, const Objective& objective,
                     std::size_t* evaluated = nullptr) {
  Evaluator ev(objective, budget);
  Rng rng(seed, bench_numerics);
  opt.minimize(ev, Eigen::MatrixXd::Zero(objective.dimension(), 2), rng);
  if (evaluated != nullptr) *evaluated += ev.used();
  return ev.used() + ev.screened();
}

// Ours at pagmo's budget: a run, the same run recorded (untimed), then its F and screen
// calls replayed in its batches.
void OursOverhead(benchmark::State& state, const char* ours, const char* theirs) {
  const std::size_t budget = run_pagmo(theirs, 1);
  OptimizerPtr opt = make_optimizer(ours);
  std::uint64_t seed = 1;
  double run_s = 0.0;
  double calls_s = 0.0;
  double evaluations = 0.0;
  std::size_t of_f = 0;
  for (auto _ : state) {
    const auto t0 = bench_clock::now();  // the problem built inside, as run_pagmo builds its own
    {
      const StepProblem p = walked().problem(walked().active(), {}, bench_numerics);
      evaluations += static_cast<double>(run_ours(*opt, budget, seed, p, &of_f));
    }
    run_s += since(t0);
    state.PauseTiming();
    const StepProblem p = walked().problem(walked().active(), {}, bench_numerics);
    Recorder rec(p);
    run_ours(*opt, budget, seed++, rec);
    state.ResumeTiming();
    const auto t1 = bench_clock::now();
    const StepProblem again = walked().problem(walked().active(), {}, bench_numerics);
    calls_s += since(t1) + replay_seconds(again, rec);
  }
  state.counters["overhead_ns_per_call"] = 1e9 * (run_s - calls_s) / evaluations;
  state.counters["overhead_ns_per_eval"] = 1e9 * (run_s - calls_s) / static_cast<double>(of_f);
}

BENCHMARK_CAPTURE(PagmoOverhead, pso, "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(OursOverhead, pso, "pso", "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PagmoOverhead, gaco, "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(OursOverhead, aco, "aco", "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(PagmoOverhead, bee_colony, "bee_colony")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(OursOverhead, hbmo_tabu, "hbmo-tabu", "bee_colony")->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(Pagmo, pso, "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, pso, "pso", "pso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Pagmo, gaco, "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, aco, "aco", "gaco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Pagmo, bee_colony, "bee_colony")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Ours, hbmo_tabu, "hbmo-tabu", "bee_colony")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmbench

BENCHMARK_MAIN();
