#include "experiments/simulate.hpp"

#include "algorithms/registry.hpp"
#include "core/random.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench {

World request_world(const SimulateRequest& rq) {
  if (rq.scenario_file) return load_scenario(*rq.scenario_file);
  return seeded_world(rq.scenario, rq.master_seed, rq.problem, rq.run);
}

Planning request_planning(const SimulateRequest& rq) {
  rq.episode.problem.validate();
  Planning planning{&find_algorithm(rq.algorithm), nullptr, nullptr};
  if (planning.algorithm->kind == AlgorithmKind::searcher) {
    planning.searcher = make_optimizer(rq.algorithm, rq.algorithm_params);
    planning.searcher->check_budget(static_cast<std::size_t>(rq.episode.problem.budget_per_robot));
  } else {
    planning.policy = make_policy(rq.algorithm, rq.algorithm_params);
  }
  return planning;
}

namespace {

// The probes' optimizers, made and checked as the episode's own is.
struct ConvergenceSetup {
  std::vector<OptimizerPtr> optimizers;
  ConvergenceOptions options;
};

ConvergenceSetup convergence_setup(const SimulateRequest& rq, std::uint64_t seed) {
  ConvergenceSetup setup;
  setup.options.every = rq.convergence.every;
  if (setup.options.every == 0) return setup;
  setup.options.solver = rq.convergence.solver;
  setup.options.seed = mix_seed(seed, 0x616e7974696d65ULL);  // "anytime"
  for (const ConvergenceRequest::Probe& p : rq.convergence.probes) {
    setup.optimizers.push_back(make_optimizer(p.algorithm, p.params));
    setup.optimizers.back()->check_budget(static_cast<std::size_t>(rq.episode.problem.budget_per_robot));
    setup.options.probes.push_back({p.solver, setup.optimizers.back().get(), hash_name(p.algorithm)});
  }
  return setup;
}

}  // namespace

SimulateResult simulate(const SimulateRequest& rq) {
  Planning planning = request_planning(rq);
  World world = request_world(rq);
  std::optional<ScenarioProvenance> provenance;
  if (!rq.scenario_file) {
    provenance = ScenarioProvenance{rq.problem, rq.run, rq.master_seed,
                                    world_seed(rq.master_seed, static_cast<std::uint64_t>(rq.problem),
                                               static_cast<std::uint64_t>(rq.run))};
  }
  const std::uint64_t seed = optimizer_seed(rq.master_seed, static_cast<std::uint64_t>(rq.problem),
                                            static_cast<std::uint64_t>(rq.run), planning.algorithm->name);
  EpisodeOptions options = rq.episode;
  options.oracle = planning.algorithm->kind == AlgorithmKind::ideal_pursuer;
  Rng rng(seed, options.numerics);
  const ConvergenceSetup traced = convergence_setup(rq, seed);
  Recording recording = planning.searcher ? run_episode(world, *planning.searcher, options, rng, &traced.options)
                                          : run_episode(world, *planning.policy, options);
  const std::vector<double> ideal = ideal_path_lengths(world);
  EpisodeMetrics metrics = compute_metrics(recording, ideal);
  return {std::move(world), provenance, seed, std::move(recording), std::move(metrics)};
}

}  // namespace swarmbench
