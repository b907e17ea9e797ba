// Microbenchmarks of the optimizer core (Google Benchmark):
//   build/ci/bench/micro [--benchmark_filter=...]
// StepProblemEvaluate/p: evaluations of F per second on paper problem p's first step
// (batches of 64 random candidates); StepProblemScreen/p: tabu-screen calls (with
// culprits) per second on the same candidates. Overhead/algorithm: each optimizer's own time per evaluation on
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

// A paper world's first step problem, with everything it points to.
struct PaperStep {
  World world;
  Knowledge k;
  std::vector<LocalTabuList> local;
  GlobalTabuList global;
  StepProblemParams params;
  std::vector<int> decision;
  Eigen::MatrixXd X;  // 64 random candidates

  explicit PaperStep(int problem)
      : world(seeded_world(paper_problem(problem), 1, static_cast<std::uint64_t>(problem), 1)),
        global(world.robot_count(), 8) {
    Perception perception;
    k = perception.observe(world);
    local = build_local_tabu(k);
    for (int i = 0; i < world.robot_count(); ++i) {
      global.visit(i, k.robots[i]);
      decision.push_back(i);
    }
    Rng rng(1);
    X.resize(static_cast<Eigen::Index>(decision.size()), 64);
    const StepProblem p = problem_of();
    for (Eigen::Index j = 0; j < X.cols(); ++j) uniform_in_box(rng, p.lower_bounds(), p.upper_bounds(), X.col(j));
  }
  StepProblem problem_of() const {
    return StepProblem({&world.config(), &params, &k, &local, &global, decision, k.robots});
  }
};

void StepProblemEvaluate(benchmark::State& state) {
  const PaperStep s(static_cast<int>(state.range(0)));
  const StepProblem p = s.problem_of();
  Eigen::VectorXd f(64);
  for (auto _ : state) {
    p.evaluate(s.X, f);
    benchmark::DoNotOptimize(f.data());
  }
  state.SetItemsProcessed(state.iterations() * s.X.cols());
  state.SetLabel(std::to_string(s.world.robot_count()) + " robots");
}
BENCHMARK(StepProblemEvaluate)->Arg(1)->Arg(11)->Arg(21)->Arg(25);

// The tabu screen with culprits (what the tabu operator asks), per candidate: its cost
// beside F's is what screen_cost = 1 stands for.
void StepProblemScreen(benchmark::State& state) {
  const PaperStep s(static_cast<int>(state.range(0)));
  const StepProblem p = s.problem_of();
  std::vector<std::uint8_t> culprits;
  for (auto _ : state) {
    for (Eigen::Index j = 0; j < s.X.cols(); ++j) {
      benchmark::DoNotOptimize(p.is_tabu(s.X.col(j), &culprits, ScreenScope::hard));
    }
  }
  state.SetItemsProcessed(state.iterations() * s.X.cols());
  state.SetLabel(std::to_string(s.world.robot_count()) + " robots");
}
BENCHMARK(StepProblemScreen)->Arg(1)->Arg(11)->Arg(21)->Arg(25);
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
BENCHMARK_CAPTURE(Overhead, es, "es");
BENCHMARK_CAPTURE(Overhead, random, "random");

}  // namespace
}  // namespace swarmbench

BENCHMARK_MAIN();
