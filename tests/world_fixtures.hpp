#pragma once
// Tiny hand-made worlds for the unit tests.
#include <initializer_list>
#include <vector>

#include "core/world.hpp"

namespace swarmbench::testing {

struct RobotSpec {
  Vec2 start;
  Vec2 goal;
  Vec2 goal_velocity = Vec2::Zero();
};

inline World make_world(std::vector<RobotSpec> robots, std::vector<MovingBox> boxes = {},
                        WorldConfig config = {}) {
  WorldState s;
  for (const auto& r : robots) {
    s.robots.push_back(r.start);
    s.goals.push_back({r.goal, r.goal_velocity});
  }
  s.captured.assign(s.robots.size(), 0);
  s.boxes = std::move(boxes);
  return World(config, std::move(s));
}

inline MovingBox box_at(Vec2 center, double side, Vec2 velocity = Vec2::Zero()) {
  return {center, side, velocity};
}

}  // namespace swarmbench::testing
