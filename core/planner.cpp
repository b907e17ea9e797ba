#include "core/planner.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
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

// The step problem posed to an optimizer: who decides, with what budget and warm start.
struct Posed {
  std::vector<int> decision;
  std::size_t budget = 0;
  double screen_cost = 1.0;
  Eigen::MatrixXd warm;
};

Posed pose(const StepProblemInput& input, const std::vector<double>& delta) {
  Posed p{input.decision, static_cast<std::size_t>(input.params->budget_per_robot) * input.decision.size(),
          input.params->screen_cost, {}};
  const auto d = static_cast<Eigen::Index>(p.decision.size());
  p.warm.resize(d, 2);
  p.warm.col(0).setZero();
  for (Eigen::Index s = 0; s < d; ++s) p.warm(s, 1) = delta[p.decision[s]];
  return p;
}

// Each probe solves a fresh copy of the problem, traced; the episode never sees it.
void probe(const StepProblemInput& input, const Posed& posed, const ConvergenceOptions& c, int step, int part,
           StepPlan& plan) {
  for (const ConvergenceProbe& p : c.probes) {
    StepProblem problem(input);
    Evaluator evaluator(problem, posed.budget, posed.screen_cost);
    ConvergenceTrace trace{step, part, p.solver, static_cast<int>(posed.decision.size()), {}};
    evaluator.record_into(&trace.points);
    Rng rng(probe_seed(c.seed, step, part, p.stream), input.numerics);
    p.optimizer->minimize(evaluator, posed.warm, rng);
    if (!evaluator.has_best()) throw std::logic_error("optimizer " + p.optimizer->name() + " evaluated no candidate");
    evaluator.finish_trace();
    plan.traces.push_back(std::move(trace));
  }
}

// Solves one step problem over input.decision, writing the decided moves into `next`
// and the chosen offsets into `delta`; adds its cost to `plan`. With `convergence`, the
// solve is the part-th of a sampled step and is traced, and the probes solve it too.
void solve(StepProblemInput input, Optimizer& optimizer, Rng& rng, std::vector<Vec2>& next,
           std::vector<double>& delta, StepPlan& plan, const ConvergenceOptions* convergence, int step, int part) {
  const Posed posed = pose(input, delta);
  std::optional<StepProblemInput> kept;  // for the probes
  if (convergence != nullptr) kept = input;
  StepProblem problem(std::move(input));
  Evaluator evaluator(problem, posed.budget, posed.screen_cost);
  ConvergenceTrace own;
  if (convergence != nullptr) {
    own = {step, part, convergence->solver, static_cast<int>(posed.decision.size()), {}};
    evaluator.record_into(&own.points);
  }
  const auto d = static_cast<Eigen::Index>(posed.decision.size());
  const std::vector<int>& decision = posed.decision;

  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  optimizer.minimize(evaluator, posed.warm, rng);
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
  if (convergence != nullptr) {
    evaluator.finish_trace();
    plan.traces.push_back(std::move(own));
    probe(*kept, posed, *convergence, step, part, plan);
  }
}

}  // namespace

std::uint64_t probe_seed(std::uint64_t seed, int step, int part, std::uint64_t stream) {
  return mix_seed(mix_seed(mix_seed(seed, static_cast<std::uint64_t>(step)), static_cast<std::uint64_t>(part)), stream);
}

Planner::Planner(const World& world, EpisodeOptions options, const ConvergenceOptions* convergence)
    : options_(options),
      convergence_(convergence != nullptr && convergence->every > 0 ? convergence : nullptr),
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
  StepProblemInput base{&world.config(), &options_.problem, &k, &local, &global_, {}, k.robots, options_.numerics};
  std::vector<int> active;
  for (int i = 0; i < world.robot_count(); ++i) {
    if (k.active[i] != 0) active.push_back(i);
  }
  const int t = world.state().t;
  const ConvergenceOptions* traced = convergence_ != nullptr && t % convergence_->every == 0 ? convergence_ : nullptr;
  if (options_.mode == PlanningMode::centralized) {
    base.decision = active;
    solve(base, optimizer, rng, plan.next, delta_, plan, traced, t, 0);
  } else {
    int part = 0;
    for (const int i : active) {
      StepProblemInput one = base;
      one.decision = {i};
      one.fixed_next = plan.next;  // decided teammates at p'_j, the rest at p_j
      solve(std::move(one), optimizer, rng, plan.next, delta_, plan, traced, t, part++);
    }
  }
  return plan;
}

}  // namespace swarmbench
