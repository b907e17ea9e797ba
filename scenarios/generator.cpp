#include "scenarios/generator.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace swarmbench {
namespace {

Vec2 random_velocity(Rng& rng, double min_speed, double max_speed) {
  const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double speed = rng.uniform(min_speed, max_speed);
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

std::span<const Setting<ScenarioParams>> scenario_settings() {
  using P = ScenarioParams;
  using Q = const P&;
  static const Setting<P> table[] = {
      {"robots", &P::robots, [](Q) { return SettingRange{1, 1000}; }, "[1, 1000]", "n, the robots (and goals)"},
      {"obstacles", &P::obstacles, [](Q) { return SettingRange{0, 100000}; }, "[0, 100000]", "m, the moving boxes"},
      {"box_side_min", &P::box_side_min, [](Q p) { return SettingRange{0.0, p.world.width, true}; }, "(0, width]",
       "a box's side ~ U[box_side_min, box_side_max]"},
      {"box_side_max", &P::box_side_max, [](Q p) { return SettingRange{p.box_side_min, p.world.width}; },
       "[box_side_min, width]", "see box_side_min"},
      {"box_speed_max_per_v", &P::box_speed_max_per_v, [](Q) { return SettingRange{0.0, 10.0}; }, "[0, 10]",
       "a box's speed ~ U[box_speed_min_per_v, this] x v, its heading uniform"},
      {"box_speed_min_per_v", &P::box_speed_min_per_v, [](Q p) { return SettingRange{0.0, p.box_speed_max_per_v}; },
       "[0, box_speed_max_per_v]", "see box_speed_max_per_v; equal, every box moves at one speed"},
      {"goal_speed_max_per_v", &P::goal_speed_max_per_v, [](Q) { return SettingRange{0.0, 10.0}; }, "[0, 10]",
       "a goal's speed ~ U[0, this x v], its heading uniform"},
      {"placement_border", &P::placement_border,
       [](Q p) { return SettingRange{p.world.robot_radius / p.world.width, 0.49}; },
       "[robot_radius / width, 0.49]", "b: starts and goals are drawn in [b W, (1 - b) W]^2"},
      {"min_start_goal_distance", &P::min_start_goal_distance, [](Q) { return SettingRange{0.0, 1.5}; }, "[0, 1.5]",
       "a robot's goal starts at least this x W from it"},
      {"min_start_spacing_per_r", &P::min_start_spacing_per_r, [](Q) { return SettingRange{2.0, 1000.0}; }, "[2, 1000]",
       "starts are pairwise at least this x r apart"},
      {"max_tries", &P::max_tries, [](Q) { return SettingRange{1, 100'000'000}; }, "[1, 100000000]",
       "rejection-sampling tries per placement before the world is refused"},
  };
  return table;
}

// Robots and obstacles first, as their ranges do not depend on the world's.
void ScenarioParams::validate() const {
  const auto table = scenario_settings();
  validate_settings(*this, table.first(2), "scenario.");
  world.validate();
  validate_settings(*this, table.subspan(2), "scenario.");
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
    box.velocity = random_velocity(rng, p.box_speed_min_per_v * v, p.box_speed_max_per_v * v);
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
      s.goals.push_back({goal, random_velocity(rng, 0.0, p.goal_speed_max_per_v * v)});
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
