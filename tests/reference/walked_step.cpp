#include "tests/reference/walked_step.hpp"

#include <algorithm>
#include <cmath>

#include "scenarios/paper_problems.hpp"

namespace swarmbench::reference {

World dense_world(int n, std::uint64_t seed) {
  ScenarioParams params = paper_problem(25);
  params.robots = n;
  params.obstacles = 2 * n;
  params.world.width = 500.0 * std::sqrt(n / 25.0);
  return generate_world(params, seed);
}

WalkedStep::WalkedStep(World world, std::uint64_t seed)
    : world_(std::move(world)), global_(world_.robot_count(), params_.memory), rng_(seed) {
  observe();
}

void WalkedStep::observe() {
  k_ = perception_.observe(world_);
  local_ = build_local_tabu(k_);
  for (int i = 0; i < world_.robot_count(); ++i) global_.visit(i, k_.robots[i]);
  next_ = k_.robots;
  for (const int i : active()) {
    const double v = std::min(world_.config().robot_speed, (k_.goals_next[i] - k_.robots[i]).norm());
    next_[i] = step_along(k_.robots[i], bearing(k_.robots[i], k_.goals_next[i]) + 0.6 * rng_.normal(), v);
  }
}

void WalkedStep::advance() {
  world_.advance(next_);
  observe();
}

std::vector<int> WalkedStep::active() const {
  std::vector<int> out;
  for (int i = 0; i < world_.robot_count(); ++i) {
    if (k_.active[i] != 0) out.push_back(i);
  }
  return out;
}

StepProblem WalkedStep::problem(std::vector<int> decision, std::vector<Vec2> fixed_next, Numerics numerics) const {
  if (fixed_next.empty()) fixed_next = k_.robots;
  return StepProblem(
      {&world_.config(), &params_, &k_, &local_, &global_, std::move(decision), std::move(fixed_next), numerics});
}

}  // namespace swarmbench::reference
