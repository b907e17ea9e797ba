// Microbenchmarks of the core (Google Benchmark). scripts/bench runs them and turns them
// into the ratios and the scaling fit of BENCHMARKS.md; by hand:
//   build/release/bench/micro [--benchmark_filter=...]
// Worlds: "p25" is paper problem 25 (run 1, master seed 1) walked 10 steps; "nN" is a
// world of N robots at problem 25's crowding (W = 500 sqrt(N / 25), m = 2N), walked 5
// steps (tests/reference/walked_step.hpp).
//   Fitness/{reference,culled}/world: F on 64 random candidates, per robot-candidate.
//   Screen/{reference,culled}/world: the tabu screen with culprits, per robot-candidate.
//   Step/algorithm/world: one centralized planning step at the default budget
//     (80 evaluations per robot), the problem built, warm-started as the planner does.
//   StepOverhead/algorithm: the share of that step spent outside F and the screen, by
//     replaying the step's own calls to F (in its batches) and the screen alone.
//   StepTraced/algorithm: Step on p25 with an anytime trace attached (beside Step/p25,
//     its cost; Step itself, against the build before traces, is the cost when off).
//   WorldStep/{reference,broad_phase}/world: World::advance with the stand-in planner's
//     moves, every pair tested (tests/reference/) against the broad phase's candidates.
//   Episode/algorithm: a whole episode of p25 (run 1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "algorithms/sampling.hpp"
#include "bench/recorder.hpp"
#include "core/episode.hpp"
#include "core/evaluator.hpp"
#include "scenarios/paper_problems.hpp"
#include "tests/reference/reference_step_problem.hpp"
#include "tests/reference/reference_world.hpp"
#include "tests/reference/walked_step.hpp"

namespace swarmbench {
namespace {

World world_named(int code) {
  return code == 0 ? seeded_world(paper_problem(25), 1, 25, 1) : reference::dense_world(code, 1);
}
std::string world_label(int code) { return code == 0 ? std::string("p25") : fmt::format("n{}", code); }

// A walked world and 64 random candidates for its centralized step problem.
struct Fixture {
  reference::WalkedStep walk;
  Eigen::MatrixXd X;
  int robots = 0;

  explicit Fixture(int code) : walk(world_named(code)) {
    for (int t = 0; t < (code == 0 ? 10 : 5); ++t) walk.advance();
    const StepProblem p = walk.problem(walk.active(), {}, bench_numerics);
    robots = p.dimension();
    X.resize(robots, 64);
    for (Eigen::Index j = 0; j < X.cols(); ++j) uniform_in_box(walk.rng(), p.lower_bounds(), p.upper_bounds(), X.col(j));
  }
};

const Fixture& fixture(int code) {
  static std::map<int, std::unique_ptr<Fixture>> cache;
  auto& slot = cache[code];
  if (!slot) slot = std::make_unique<Fixture>(code);
  return *slot;
}

void per_robot_candidate(benchmark::State& state, const Fixture& s) {
  const double items = static_cast<double>(s.X.cols()) * s.robots;
  // Seconds per robot-candidate (Google Benchmark prints it with a prefix: 65n is 65 ns).
  state.counters["per_robot_candidate"] =
      benchmark::Counter(items, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(fmt::format("{}, {} robots", world_label(static_cast<int>(state.range(0))), s.robots));
}

// The reference as it first ran: numerics v1 (libm's sine, one robot at a time).
StepProblemInput as_first_run(const StepProblem& p) {
  StepProblemInput in = p.input();
  in.numerics = Numerics::v1;
  return in;
}

void Fitness(benchmark::State& state, bool culled) {
  const Fixture& s = fixture(static_cast<int>(state.range(0)));
  const StepProblem p = s.walk.problem(s.walk.active(), {}, bench_numerics);
  const StepProblemInput first = as_first_run(p);
  Eigen::VectorXd f(s.X.cols());
  for (auto _ : state) {
    if (culled) {
      p.evaluate(s.X, f);
    } else {
      for (Eigen::Index j = 0; j < s.X.cols(); ++j) f(j) = reference::terms(first, s.X.col(j)).fitness;
    }
    benchmark::DoNotOptimize(f.data());
  }
  per_robot_candidate(state, s);
}
BENCHMARK_CAPTURE(Fitness, reference, false)->Arg(0)->Arg(5)->Arg(25)->Arg(100)->Arg(400);
BENCHMARK_CAPTURE(Fitness, culled, true)->Arg(0)->Arg(5)->Arg(25)->Arg(100)->Arg(400);

// The screen with culprits, as the tabu operator asks it.
void Screen(benchmark::State& state, bool culled) {
  const Fixture& s = fixture(static_cast<int>(state.range(0)));
  const StepProblem p = s.walk.problem(s.walk.active(), {}, bench_numerics);
  const StepProblemInput first = as_first_run(p);
  std::vector<std::uint8_t> culprits;
  for (auto _ : state) {
    for (Eigen::Index j = 0; j < s.X.cols(); ++j) {
      benchmark::DoNotOptimize(culled ? p.is_tabu(s.X.col(j), &culprits, ScreenScope::hard)
                                      : reference::is_tabu(first, s.X.col(j), &culprits, ScreenScope::hard));
    }
  }
  per_robot_candidate(state, s);
}
BENCHMARK_CAPTURE(Screen, reference, false)->Arg(0)->Arg(25)->Arg(100)->Arg(400);
BENCHMARK_CAPTURE(Screen, culled, true)->Arg(0)->Arg(25)->Arg(100)->Arg(400);

// One planning step on `objective` at the default budget and screen cost.
void plan_on(const Objective& objective, Optimizer& opt, std::uint64_t seed) {
  const StepProblemParams params;
  Evaluator ev(objective, static_cast<std::size_t>(params.budget_per_robot) * objective.dimension(), params.screen_cost);
  Rng rng(seed, bench_numerics);
  opt.minimize(ev, Eigen::MatrixXd::Zero(objective.dimension(), 2), rng);
  benchmark::DoNotOptimize(ev.best_f());
}

// One planning step as the planner runs it: the problem built, the budget metered.
void plan_once(const Fixture& s, Optimizer& opt, std::uint64_t seed) {
  plan_on(s.walk.problem(s.walk.active(), {}, bench_numerics), opt, seed);
}

void Step(benchmark::State& state, const char* algorithm) {
  const Fixture& s = fixture(static_cast<int>(state.range(0)));
  OptimizerPtr opt = make_optimizer(algorithm);
  std::uint64_t seed = 1;
  for (auto _ : state) plan_once(s, *opt, seed++);
  state.SetLabel(fmt::format("{}, {} robots", world_label(static_cast<int>(state.range(0))), s.robots));
}
#define STEP_SIZES Arg(0)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond)
BENCHMARK_CAPTURE(Step, hbmo_tabu, "hbmo-tabu")->STEP_SIZES;
BENCHMARK_CAPTURE(Step, aco, "aco")->STEP_SIZES;
BENCHMARK_CAPTURE(Step, pso, "pso")->STEP_SIZES;

// Step on p25 with the Evaluator appending each improvement to a trace.
void StepTraced(benchmark::State& state, const char* algorithm) {
  const Fixture& s = fixture(0);
  const StepProblem objective = s.walk.problem(s.walk.active(), {}, bench_numerics);
  OptimizerPtr opt = make_optimizer(algorithm);
  const StepProblemParams params;
  std::vector<ConvergencePoint> trace;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Evaluator ev(objective, static_cast<std::size_t>(params.budget_per_robot) * objective.dimension(), params.screen_cost);
    trace.clear();
    ev.record_into(&trace);
    Rng rng(seed++, bench_numerics);
    opt->minimize(ev, Eigen::MatrixXd::Zero(objective.dimension(), 2), rng);
    ev.finish_trace();
    benchmark::DoNotOptimize(trace.data());
  }
  state.SetLabel(fmt::format("{}, {} robots, {} points", world_label(0), s.robots, trace.size()));
}
BENCHMARK_CAPTURE(StepTraced, hbmo_tabu, "hbmo-tabu")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StepTraced, aco, "aco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StepTraced, pso, "pso")->Unit(benchmark::kMillisecond);

void StepOverhead(benchmark::State& state, const char* algorithm) {
  const Fixture& s = fixture(0);
  OptimizerPtr opt = make_optimizer(algorithm);
  double step_s = 0.0;
  double calls_s = 0.0;
  std::uint64_t seed = 1;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = clock::now();
    plan_once(s, *opt, seed);
    const auto t1 = clock::now();
    // The same step again, recorded (untimed), then its calls alone.
    state.PauseTiming();
    const StepProblem p = s.walk.problem(s.walk.active(), {}, bench_numerics);
    Recorder rec(p);
    plan_on(rec, *opt, seed++);
    state.ResumeTiming();
    const auto t2 = clock::now();  // the problem built, as the step built its own
    const StepProblem again = s.walk.problem(s.walk.active(), {}, bench_numerics);
    calls_s += std::chrono::duration<double>(clock::now() - t2).count() + replay_seconds(again, rec);
    step_s += std::chrono::duration<double>(t1 - t0).count();
  }
  state.counters["overhead_share"] = 1.0 - calls_s / step_s;
  state.counters["step_ms"] = 1e3 * step_s / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(StepOverhead, hbmo_tabu, "hbmo-tabu")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StepOverhead, aco, "aco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(StepOverhead, pso, "pso")->Unit(benchmark::kMillisecond);

void WorldStep(benchmark::State& state, bool reference) {
  const Fixture& s = fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    World w = s.walk.world();
    WorldState copy = w.state();
    state.ResumeTiming();
    if (reference) {
      benchmark::DoNotOptimize(reference::reference_advance(w.config(), copy, s.walk.planned()));
    } else {
      benchmark::DoNotOptimize(w.advance(s.walk.planned()));
    }
  }
  state.SetLabel(world_label(static_cast<int>(state.range(0))));
}
#define WORLD_SIZES Arg(0)->Arg(25)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond)
BENCHMARK_CAPTURE(WorldStep, reference, true)->WORLD_SIZES;
BENCHMARK_CAPTURE(WorldStep, broad_phase, false)->WORLD_SIZES;

void Episode(benchmark::State& state, const char* algorithm) {
  const World world = seeded_world(paper_problem(25), 1, 25, 1);
  OptimizerPtr opt = make_optimizer(algorithm);
  std::uint64_t seed = 1;
  EpisodeOptions options;
  options.numerics = bench_numerics;
  for (auto _ : state) {
    Rng rng(seed++, bench_numerics);
    benchmark::DoNotOptimize(run_episode(world, *opt, options, rng).steps());
  }
}
BENCHMARK_CAPTURE(Episode, hbmo_tabu, "hbmo-tabu")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Episode, aco, "aco")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Episode, pso, "pso")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarmbench

BENCHMARK_MAIN();
