#include "core/episode.hpp"

#include <chrono>

#include "core/perception.hpp"
#include "core/tabu.hpp"

namespace swarmbench {

Frame snapshot(const WorldState& state) {
  Frame f;
  f.t = state.t;
  f.robots = state.robots;
  for (const MovingGoal& g : state.goals) f.goals.push_back(g.position);
  for (const MovingBox& b : state.boxes) f.boxes.push_back(b.center);
  f.captured = state.captured;
  return f;
}

namespace {

struct Planned {
  std::size_t evaluations = 0;
  double seconds = 0.0;
};

// Solves one step problem over `decision`, writing the decided moves into `next`
// and the chosen offsets into `delta`.
Planned plan(StepProblemInput input, Optimizer& optimizer, Rng& rng, std::vector<Vec2>& next,
             std::vector<double>& delta) {
  const auto budget = static_cast<std::size_t>(input.params->budget_per_robot) *
                      input.decision.size();
  const std::vector<int> decision = input.decision;
  StepProblem problem(std::move(input));
  Evaluator evaluator(problem, budget);
  const auto d = static_cast<Eigen::Index>(decision.size());
  Eigen::MatrixXd warm(d, 2);
  warm.col(0).setZero();
  for (Eigen::Index s = 0; s < d; ++s) warm(s, 1) = delta[decision[s]];

  const auto start = std::chrono::steady_clock::now();
  optimizer.minimize(evaluator, warm, rng);
  const auto stop = std::chrono::steady_clock::now();
  if (!evaluator.has_best()) {
    throw std::logic_error("optimizer " + optimizer.name() + " evaluated no candidate");
  }
  const Eigen::VectorXd& x = evaluator.best_x();
  const std::vector<Vec2> moves = problem.next_positions(x);
  for (Eigen::Index s = 0; s < d; ++s) {
    next[decision[s]] = moves[s];
    delta[decision[s]] = x(s);
  }
  return {evaluator.used(), std::chrono::duration<double>(stop - start).count()};
}

}  // namespace

Recording run_episode(World world, Optimizer& optimizer, const EpisodeOptions& options, Rng& rng) {
  options.problem.validate();
  const WorldConfig& config = world.config();
  const int n = world.robot_count();
  Recording rec;
  rec.config = config;
  for (const MovingBox& b : world.state().boxes) rec.box_sides.push_back(b.side);
  rec.frames.push_back(snapshot(world.state()));

  Perception perception;
  GlobalTabuList global(n, options.problem.memory);
  for (int i = 0; i < n; ++i) global.visit(i, world.state().robots[i]);
  std::vector<double> delta(n, 0.0);

  while (!world.finished()) {
    const Knowledge k =
        options.oracle ? Perception::observe_oracle(world) : perception.observe(world);
    const std::vector<LocalTabuList> local = build_local_tabu(k);
    std::vector<Vec2> next = k.robots;
    StepProblemInput base{&config, &options.problem, &k, &local, &global, {}, k.robots};
    std::vector<int> active;
    for (int i = 0; i < n; ++i) {
      if (k.active[i] != 0) active.push_back(i);
    }
    Planned total;
    if (options.mode == PlanningMode::centralized) {
      base.decision = active;
      total = plan(base, optimizer, rng, next, delta);
    } else {
      for (const int i : active) {
        StepProblemInput one = base;
        one.decision = {i};
        one.fixed_next = next;  // decided teammates at p'_j, the rest at p_j
        const Planned p = plan(std::move(one), optimizer, rng, next, delta);
        total.evaluations += p.evaluations;
        total.seconds += p.seconds;
      }
    }
    rec.evaluations.push_back(total.evaluations);
    rec.planning_seconds.push_back(total.seconds);

    const auto collisions = world.advance(next, !options.oracle);
    rec.collisions.insert(rec.collisions.end(), collisions.begin(), collisions.end());
    for (int i = 0; i < n; ++i) global.visit(i, world.state().robots[i]);
    rec.frames.push_back(snapshot(world.state()));
  }
  return rec;
}

}  // namespace swarmbench
