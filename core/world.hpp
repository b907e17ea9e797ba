#pragma once
// The kinematic world of protocol §1: robots (discs), moving square boxes and moving
// point goals in the square [0, W]^2, stepped in discrete time (dt = 1).
//
// Order of one step t -> t+1 (World::advance):
//   1. boxes and uncaptured goals move at constant velocity, reflecting off the walls;
//   2. each active robot's proposed move is checked against the TRUE geometry at t+1:
//      a move whose segment comes closer than r to a box is blocked (the robot stays and
//      an obstacle collision is counted) unless the robot already lies within r of that
//      box, so a robot inside a box may always leave it;
//   3. moves that bring two robots closer than 2r are undone (for every mover of the
//      pair, until no such pair is left) and one robot-robot collision per pair is
//      counted;
//   4. a robot that ends the step within r of a box (a box swept over it) counts an
//      obstacle collision, at most one per robot per step;
//   5. robot i is captured when ||C_i - G_i|| <= r; it and its goal stop for good and
//      take no further part (a captured robot docks with its target).
// With blocking off (the oracle's ghost world) steps 2-3 never move a robot back, but
// contacts are still counted.
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"

namespace swarmbench {

struct WorldConfig {
  double width = 500.0;         // W
  double robot_radius = 5.0;    // r
  double robot_speed = 16.0;    // v, units per step, shared by all robots
  int horizon = 150;            // H, steps
  double sensing_range = 80.0;  // R_s, robot centre to box boundary

  // Throws Error naming the first field that is not finite or out of range.
  void validate() const;
};

struct MovingBox {
  Vec2 center;
  double side = 0.0;
  Vec2 velocity;
  Box shape() const { return Box::square(center, side); }
};

struct MovingGoal {
  Vec2 position;
  Vec2 velocity;
};

struct WorldState {
  int t = 0;
  std::vector<Vec2> robots;
  std::vector<std::uint8_t> captured;  // 0/1 per robot
  std::vector<MovingGoal> goals;       // goal i belongs to robot i
  std::vector<MovingBox> boxes;
};

enum class CollisionKind : std::uint8_t { obstacle, robot };

struct Collision {
  int step = 0;   // the step t+1 at which it happened
  int robot = 0;  // for robot-robot, the lower index
  int other = 0;  // box index or the other robot's index
  CollisionKind kind = CollisionKind::obstacle;
  bool blocked = false;  // the move was undone (false: swept over, or a ghost contact)
};

// One step of motion for a box and a goal, shared with the oracle so both move alike.
void advance_box(MovingBox& box, double width);
void advance_goal(MovingGoal& goal, double width);

class World {
 public:
  // Validates the configuration and the state (sizes agree, everything finite and
  // inside the workspace, robots pairwise at least 2r apart); throws Error otherwise.
  World(WorldConfig config, WorldState initial);

  const WorldConfig& config() const { return config_; }
  const WorldState& state() const { return state_; }
  int robot_count() const { return static_cast<int>(state_.robots.size()); }
  int active_count() const;
  bool finished() const;

  // Advances one step; proposed[i] is robot i's intended position (ignored once
  // captured). Returns the collisions of this step.
  std::vector<Collision> advance(std::span<const Vec2> proposed, bool blocking = true);

 private:
  WorldConfig config_;
  WorldState state_;
};

}  // namespace swarmbench
