#pragma once
// The contract of a planner that decides from what the team knows instead of searching
// the step problem's F: the robotics baselines (ORCA).
//
// next_positions() gets exactly what every planner gets, the step's Knowledge (sensed
// boxes with their eq. (1)-(2) predictions, teammates' and goals' positions) and the
// world's fixed parameters, and returns every robot's next position: an active robot's
// move at most v long (a policy may slow down), an inactive robot where it stands. It
// asks no objective anything, so it costs no evaluations of F; its thread CPU time is
// measured like an optimizer's. It may keep state between the steps of one episode
// (say, the teammates' last positions, for their velocities); one instance per episode,
// not thread-safe. parameters() is as Optimizer::parameters().
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/optimizer.hpp"  // ParamValues
#include "core/perception.hpp"
#include "core/world.hpp"

namespace swarmbench {

class LocalPolicy {
 public:
  virtual ~LocalPolicy() = default;
  virtual std::string name() const = 0;
  virtual std::vector<Vec2> next_positions(const Knowledge& knowledge, const WorldConfig& config) = 0;
  virtual ParamValues parameters() const { return {}; }
};

using LocalPolicyPtr = std::unique_ptr<LocalPolicy>;

}  // namespace swarmbench
