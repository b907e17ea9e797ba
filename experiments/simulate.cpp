#include "experiments/simulate.hpp"

#include "algorithms/registry.hpp"
#include "core/random.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench {

World request_world(const SimulateRequest& rq) {
  if (rq.scenario_file) return load_scenario(*rq.scenario_file);
  return seeded_world(rq.scenario, rq.master_seed, rq.problem, rq.run);
}

OptimizerPtr request_optimizer(const SimulateRequest& rq) {
  rq.episode.problem.validate();
  OptimizerPtr optimizer = make_optimizer(rq.algorithm, rq.algorithm_params);
  optimizer->check_budget(static_cast<std::size_t>(rq.episode.problem.budget_per_robot));
  return optimizer;
}

SimulateResult simulate(const SimulateRequest& rq) {
  const AlgorithmInfo& algorithm = find_algorithm(rq.algorithm);
  OptimizerPtr optimizer = request_optimizer(rq);
  World world = request_world(rq);
  std::optional<ScenarioProvenance> provenance;
  if (!rq.scenario_file) {
    provenance = ScenarioProvenance{rq.problem, rq.run, rq.master_seed,
                                    world_seed(rq.master_seed, static_cast<std::uint64_t>(rq.problem),
                                               static_cast<std::uint64_t>(rq.run))};
  }
  const std::uint64_t seed = optimizer_seed(rq.master_seed, static_cast<std::uint64_t>(rq.problem),
                                            static_cast<std::uint64_t>(rq.run), algorithm.name);
  EpisodeOptions options = rq.episode;
  options.oracle = algorithm.oracle_episode;
  Rng rng(seed);
  Recording recording = run_episode(world, *optimizer, options, rng);
  const std::vector<double> ideal = ideal_path_lengths(world);
  EpisodeMetrics metrics = compute_metrics(recording, ideal);
  return {std::move(world), provenance, seed, std::move(recording), std::move(metrics)};
}

}  // namespace swarmbench
