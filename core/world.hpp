#pragma once
// The kinematic world of protocol §1: robots (discs), moving square boxes and moving
// point goals in the square [0, W]^2, stepped in discrete time (dt = 1).
//
// Order of one step t -> t+1 (World::advance). Every test is swept: exact for the
// robot's straight move against the box's true path, split at each wall bounce
// (core/box_sweep.hpp), and for two robots' straight moves against each other.
//   1. boxes and uncaptured goals move at constant velocity, reflecting off the walls;
//   2. each active robot's proposed move is checked against every TRUE box. A robot
//      clear of the box at t (at least r away) is blocked when its path, relative to the
//      moving box, comes closer than r; a robot in contact at t is blocked when its path
//      goes deeper (its signed distance to the box falls below its value at t), so it may
//      back away or slide along but never cross. Each box that blocks is one box_blocked
//      collision; a move no box blocks that ends outside [r, W - r]^2 is blocked by the
//      wall (one wall collision). A blocked robot stays;
//   3. two robots whose paths, relative to each other, come closer than 2r are in
//      conflict. All conflicts of the current moves are found at once, then every robot
//      in one stays; again until none is left (staying can expose another). The outcome
//      does not depend on the robots' order. One robot collision per pair per step;
//   4. each box that did not block the robot counts one box_swept collision when it
//      reached the robot during the step (clear at t, its final path relative to the box
//      comes within r) or the robot ends the step within r of it;
//   5. robot i is captured when ||C_i - G_i|| <= r; it and its goal stop for good and
//      take no further part (a captured robot docks with its target).
// So a robot has at most one event per box (blocked or swept) and one wall event per
// step, and one robot event per conflicting teammate. A robot in contact that backs
// away and ends clear counts nothing: its contact was counted when it began. With
// blocking off (the oracle's ghost world) steps 2-3 never move a robot back, but
// contacts are still counted.
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry.hpp"
#include "core/settings.hpp"

namespace swarmbench {

// The rules' version, part of every experiment's hash: results made under other rules
// are never replayed, grown or mixed as this build's. 1: contacts at the ends of a step;
// 2: swept contacts; 3: no deeper in contact, one event per box, order-free conflicts,
// bounces split.
inline constexpr int world_rules_version = 3;

// The defaults are the paper's; world_settings() gives each field's range and meaning.
struct WorldConfig {
  double width = 500.0;         // W
  double robot_radius = 5.0;    // r
  double robot_speed = 16.0;    // v, units per step, shared by all robots
  int horizon = 150;            // H, steps
  double sensing_range = 80.0;  // R_s, robot centre to box boundary

  // Throws Error naming the first field ("world.<key>") that is not finite or out of range.
  void validate() const;
};

// WorldConfig's settings, in validation order (a range may depend on an earlier field).
std::span<const Setting<WorldConfig>> world_settings();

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

// The kinds of contact, one per event (see World::advance for the rules).
enum class CollisionKind : std::uint8_t { box_blocked, box_swept, robot, wall };
const char* collision_kind_name(CollisionKind kind);  // "box_blocked", ...

struct Collision {
  int step = 0;   // the step t+1 at which it happened
  int robot = 0;  // for robot-robot, the lower index
  int other = 0;  // box index, the other robot's index, or -1 for a wall
  CollisionKind kind = CollisionKind::box_blocked;
  bool blocked = false;  // the move was undone (false: swept over, or a ghost contact)
  bool is_box() const { return kind == CollisionKind::box_blocked || kind == CollisionKind::box_swept; }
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
