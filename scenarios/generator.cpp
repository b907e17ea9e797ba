#include "scenarios/generator.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace swarmbench {
namespace {

Vec2 random_velocity(Rng& rng, double max_speed) {
  const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double speed = rng.uniform(0.0, max_speed);
  return speed * Vec2(std::cos(heading), std::sin(heading));
}

// A point uniform in [lo, hi)^2. The draws are sequenced, y first: as arguments of one
// call their order would be the compiler's (GCC drew y first, clang x), and so would
// every world.
Vec2 uniform_in_square(Rng& rng, double lo, double hi) {
  const double y = rng.uniform(lo, hi);
  const double x = rng.uniform(lo, hi);
  return Vec2(x, y);
}

}  // namespace

void ScenarioParams::validate() const {
  require_in_range("scenario.robots", robots, 1, 1000);
  require_in_range("scenario.obstacles", obstacles, 0, 100000);
  world.validate();
  require_in_open_closed("scenario.box_side_min", box_side_min, 0.0, world.width);
  require_in_range("scenario.box_side_max", box_side_max, box_side_min, world.width);
  require_in_range("scenario.box_speed_max_per_v", box_speed_max_per_v, 0.0, 10.0);
  require_in_range("scenario.goal_speed_max_per_v", goal_speed_max_per_v, 0.0, 10.0);
  require_in_range("scenario.placement_border", placement_border,
                   world.robot_radius / world.width, 0.49);
  require_in_range("scenario.min_start_goal_distance", min_start_goal_distance, 0.0, 1.5);
  require_in_range("scenario.min_start_spacing_per_r", min_start_spacing_per_r, 2.0, 1000.0);
  require_in_range("scenario.max_tries", max_tries, 1, 100'000'000);
}

World generate_world(const ScenarioParams& p, std::uint64_t seed) {
  p.validate();
  Rng rng(seed);
  const double w = p.world.width;
  const double r = p.world.robot_radius;
  const double v = p.world.robot_speed;
  WorldState s;
  for (int b = 0; b < p.obstacles; ++b) {
    MovingBox box;
    box.side = rng.uniform(p.box_side_min, p.box_side_max);
    const double half = 0.5 * box.side;
    box.center = uniform_in_square(rng, half, w - half);
    box.velocity = random_velocity(rng, p.box_speed_max_per_v * v);
    s.boxes.push_back(box);
  }
  const double lo = p.placement_border * w;
  const double hi = (1.0 - p.placement_border) * w;
  auto uniform_point = [&] { return uniform_in_square(rng, lo, hi); };
  for (int i = 0; i < p.robots; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < p.max_tries && !placed; ++attempt) {
      const Vec2 start = uniform_point();
      bool ok = true;
      for (const Vec2& other : s.robots) ok = ok && (start - other).norm() >= p.min_start_spacing_per_r * r;
      for (const MovingBox& box : s.boxes) ok = ok && point_box_distance(start, box.shape()) >= r;
      if (!ok) continue;
      const Vec2 goal = uniform_point();
      if ((start - goal).norm() < p.min_start_goal_distance * w) continue;
      s.robots.push_back(start);
      s.goals.push_back({goal, random_velocity(rng, p.goal_speed_max_per_v * v)});
      placed = true;
    }
    if (!placed) {
      throw Error(fmt::format(
          "scenario.placement: no valid start and goal for robot {} of {} after {} tries "
          "(robots={}, obstacles={}, width={}, robot_radius={}, start spacing {}r, start-goal "
          "distance >= {}W); lower robots or obstacles, or raise width",
          i + 1, p.robots, p.max_tries, p.robots, p.obstacles, w, r, p.min_start_spacing_per_r,
          p.min_start_goal_distance));
    }
  }
  s.captured.assign(s.robots.size(), 0);
  return World(p.world, std::move(s));
}

}  // namespace swarmbench
