#include "core/planner.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/evaluator.hpp"

namespace swarmbench {
namespace {

// CPU time of the calling thread: unlike wall time, it does not grow with machine load.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Solves one step problem over input.decision, writing the decided moves into `next`
// and the chosen offsets into `delta`; adds its cost to `plan`.
void solve(StepProblemInput input, Optimizer& optimizer, Rng& rng, std::vector<Vec2>& next,
           std::vector<double>& delta, StepPlan& plan) {
  const auto budget = static_cast<std::size_t>(input.params->budget_per_robot) * input.decision.size();
  const double screen_cost = input.params->screen_cost;
  const std::vector<int> decision = input.decision;
  StepProblem problem(std::move(input));
  Evaluator evaluator(problem, budget, screen_cost);
  const auto d = static_cast<Eigen::Index>(decision.size());
  Eigen::MatrixXd warm(d, 2);
  warm.col(0).setZero();
  for (Eigen::Index s = 0; s < d; ++s) warm(s, 1) = delta[decision[s]];

  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  optimizer.minimize(evaluator, warm, rng);
  const auto stop = std::chrono::steady_clock::now();
  const double cpu_stop = thread_cpu_seconds();
  if (!evaluator.has_best()) throw std::logic_error("optimizer " + optimizer.name() + " evaluated no candidate");
  const Eigen::VectorXd& x = evaluator.best_x();
  const std::vector<Vec2> moves = problem.next_positions(x);
  const std::vector<double> headings = problem.headings(x);
  for (Eigen::Index s = 0; s < d; ++s) {
    next[decision[s]] = moves[s];
    delta[decision[s]] = x(s);
    plan.delta[decision[s]] = x(s);
    plan.heading[decision[s]] = headings[static_cast<std::size_t>(s)];
  }
  plan.evaluations += evaluator.used();
  plan.screens += evaluator.screened();
  plan.seconds += std::chrono::duration<double>(stop - start).count();
  plan.cpu_seconds += cpu_stop - cpu_start;
}

}  // namespace

Planner::Planner(const World& world, EpisodeOptions options)
    : options_(options),
      global_(world.robot_count(), options.problem.memory),
      delta_(static_cast<std::size_t>(world.robot_count()), 0.0) {
  options_.problem.validate();
  record(world);
}

void Planner::record(const World& world) {
  for (int i = 0; i < world.robot_count(); ++i) global_.visit(i, world.state().robots[i]);
}

namespace {

// Every robot where it stands, nothing chosen yet.
StepPlan empty_plan(const Knowledge& k) {
  StepPlan plan;
  plan.next = k.robots;
  plan.delta.assign(k.robots.size(), std::numeric_limits<double>::quiet_NaN());
  plan.heading = plan.delta;
  return plan;
}

// A local policy's moves, checked: every active robot moves at most v, the rest stay.
void plan_by_policy(const World& world, const Knowledge& k, LocalPolicy& policy, StepPlan& plan) {
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  std::vector<Vec2> next = policy.next_positions(k, world.config());
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  plan.cpu_seconds = thread_cpu_seconds() - cpu_start;
  if (next.size() != k.robots.size()) throw std::logic_error("local policy: one next position per robot expected");
  const double v = world.config().robot_speed;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (k.active[i] == 0) {
      next[i] = k.robots[i];
      continue;
    }
    const Vec2 move = next[i] - k.robots[i];
    if (!move.allFinite() || move.norm() > v * (1.0 + 1e-12)) {
      throw std::logic_error("local policy: a move longer than the robot speed v, or not finite");
    }
    plan.heading[i] = move.norm() > 0.0 ? std::atan2(move.y(), move.x()) : std::numeric_limits<double>::quiet_NaN();
  }
  plan.next = std::move(next);
}

}  // namespace

Knowledge Planner::observe(const World& world) {
  return options_.oracle ? Perception::observe_oracle(world) : perception_.observe(world);
}

StepPlan Planner::plan(const World& world, LocalPolicy& policy) {
  const Knowledge k = observe(world);
  StepPlan plan = empty_plan(k);
  plan_by_policy(world, k, policy, plan);
  return plan;
}

StepPlan Planner::plan(const World& world, Optimizer& optimizer, Rng& rng) {
  const Knowledge k = observe(world);
  const std::vector<LocalTabuList> local = build_local_tabu(k);
  StepPlan plan = empty_plan(k);
  StepProblemInput base{&world.config(), &options_.problem, &k, &local, &global_, {}, k.robots};
  std::vector<int> active;
  for (int i = 0; i < world.robot_count(); ++i) {
    if (k.active[i] != 0) active.push_back(i);
  }
  if (options_.mode == PlanningMode::centralized) {
    base.decision = active;
    solve(base, optimizer, rng, plan.next, delta_, plan);
  } else {
    for (const int i : active) {
      StepProblemInput one = base;
      one.decision = {i};
      one.fixed_next = plan.next;  // decided teammates at p'_j, the rest at p_j
      solve(std::move(one), optimizer, rng, plan.next, delta_, plan);
    }
  }
  return plan;
}

}  // namespace swarmbench
