#pragma once
// The two tabu lists of the paper's §2.4-2.5 (protocol §3).
//  - Local list, one per robot: the regions its perception says an obstacle occupies,
//    now and predicted at t+1. A move whose segment comes within r + margin of one of
//    them is a hard-constraint violation. Rebuilt every step from fresh Knowledge, so
//    stale sightings of moving boxes never block free space.
//  - Global list: each robot's last L visited positions (its current one included).
//    Landing within rho of one is a soft violation, which stops oscillation and the
//    "robot loss" the paper describes.
#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/perception.hpp"

namespace swarmbench {

struct LocalTabuList {
  std::vector<Box> regions;
};

// One local list per robot from what each robot perceives.
std::vector<LocalTabuList> build_local_tabu(const Knowledge& knowledge);

class GlobalTabuList {
 public:
  GlobalTabuList(int robots, int memory);
  // Appends robot's position, forgetting the oldest beyond `memory`.
  void visit(int robot, const Vec2& position);
  std::span<const Vec2> visited(int robot) const;
  int memory() const { return memory_; }

 private:
  int memory_;
  std::vector<std::vector<Vec2>> visited_;  // oldest first
};

}  // namespace swarmbench
