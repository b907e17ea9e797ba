#include "scenarios/paper_problems.hpp"

#include "core/error.hpp"
#include "core/random.hpp"

namespace swarmbench {

ScenarioParams paper_problem(int problem) {
  require_in_range("problem", problem, 1, paper_problem_count);
  ScenarioParams p;
  p.robots = 5 * (1 + (problem - 1) / 5);
  p.obstacles = 10 * (1 + (problem - 1) % 5);
  p.world.robot_speed = 16.0;
  return p;
}

World seeded_world(const ScenarioParams& params, std::uint64_t master, int problem, int run) {
  require_in_range("problem", problem, 0, 1'000'000);
  require_in_range("run", run, 1, 1'000'000);
  return generate_world(params, world_seed(master, static_cast<std::uint64_t>(problem),
                                           static_cast<std::uint64_t>(run)));
}

}  // namespace swarmbench
