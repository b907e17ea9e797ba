#pragma once
// What robots know (protocol §2). The planner sees the world only through Knowledge:
// robot positions (GPS), each goal's current position and its predicted position at
// t+1, and the boxes each robot senses, with their observed and predicted shapes.
//
// Prediction follows the paper's eq. (1)-(2): a box (or goal) observed at t-1 and t
// moves on by its last one-step displacement; one seen for the first time is assumed
// static. Box observations are pooled over the team (the centralized planner shares
// its sensors); each robot's list holds the boxes within R_s of that robot.
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/world.hpp"

namespace swarmbench {

struct ObservedBox {
  int index = 0;  // the box's identity, as a camera tracking it would report
  Box now;        // observed at t
  Box next;       // predicted at t+1
};

struct Knowledge {
  int t = 0;
  std::vector<Vec2> robots;
  std::vector<std::uint8_t> active;               // not yet captured
  std::vector<Vec2> goals;                        // G_i(t)
  std::vector<Vec2> goals_next;                   // predicted G_i(t+1)
  std::vector<std::vector<ObservedBox>> visible;  // per robot
};

class Perception {
 public:
  // Observes the world at its current time; call once per step, in step order.
  Knowledge observe(const World& world);
  // The oracle's view: true goal positions at t+1 (obstacles are ignored, none listed).
  static Knowledge observe_oracle(const World& world);

 private:
  std::vector<int> box_seen_at_;  // last step a box was seen by the team, -1 never
  std::vector<Vec2> box_seen_center_;
  std::vector<Vec2> previous_goals_;
  int previous_t_ = -1;
};

}  // namespace swarmbench
