// Microbenchmarks of the optimizer core (Google Benchmark):
//   build/ci/bench/micro [--benchmark_filter=...]
// StepProblem/n: evaluations of F per second on a paper world with n robots (batches of
// 64 random candidates). Overhead/algorithm: each optimizer's own time per evaluation on
// a 10-D sphere, whose cost is negligible, at the per-step budget of 10 robots.
#include <benchmark/benchmark.h>

#include "algorithms/registry.hpp"
#include "algorithms/sampling.hpp"
#include "core/evaluator.hpp"
#include "core/perception.hpp"
#include "core/step_problem.hpp"
#include "core/tabu.hpp"
#include "scenarios/paper_problems.hpp"
#include "scenarios/standard_functions.hpp"

namespace swarmbench {
namespace {

void StepProblemEvaluate(benchmark::State& state) {
  const int problem = static_cast<int>(state.range(0));
  const World world = seeded_world(paper_problem(problem), 1, static_cast<std::uint64_t>(problem), 1);
  Perception perception;
  const Knowledge k = perception.observe(world);
  const std::vector<LocalTabuList> local = build_local_tabu(k);
  GlobalTabuList global(world.robot_count(), 8);
  for (int i = 0; i < world.robot_count(); ++i) global.visit(i, k.robots[i]);
  const StepProblemParams params;
  std::vector<int> decision(static_cast<std::size_t>(world.robot_count()));
  for (int i = 0; i < world.robot_count(); ++i) decision[static_cast<std::size_t>(i)] = i;
  const StepProblem p({&world.config(), &params, &k, &local, &global, decision, k.robots});
  Rng rng(1);
  Eigen::MatrixXd X(p.dimension(), 64);
  for (Eigen::Index j = 0; j < X.cols(); ++j) uniform_in_box(rng, p.lower_bounds(), p.upper_bounds(), X.col(j));
  Eigen::VectorXd f(64);
  for (auto _ : state) {
    p.evaluate(X, f);
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(state.iterations() * X.cols());
  state.SetLabel(std::to_string(world.robot_count()) + " robots");
}
BENCHMARK(StepProblemEvaluate)->Arg(1)->Arg(11)->Arg(21)->Arg(25);

void Overhead(benchmark::State& state, const char* algorithm) {
  const StandardFunction sphere(StandardFunction::Kind::sphere, 10);
  const Eigen::MatrixXd warm = Eigen::MatrixXd::Constant(10, 2, 1.0);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    OptimizerPtr opt = make_optimizer(algorithm);
    Evaluator ev(sphere, 800);
    Rng rng(seed++);
    opt->minimize(ev, warm, rng);
    benchmark::DoNotOptimize(ev.best_f());
  }
  state.SetItemsProcessed(state.iterations() * 800);
}
BENCHMARK_CAPTURE(Overhead, hbmo_tabu, "hbmo-tabu");
BENCHMARK_CAPTURE(Overhead, hbmo, "hbmo");
BENCHMARK_CAPTURE(Overhead, aco, "aco");
BENCHMARK_CAPTURE(Overhead, pso, "pso");
BENCHMARK_CAPTURE(Overhead, random, "random");

}  // namespace
}  // namespace swarmbench

BENCHMARK_MAIN();
