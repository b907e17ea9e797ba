#pragma once
// ORCA, optimal reciprocal collision avoidance (van den Berg, Guy, Lin, Manocha,
// "Reciprocal n-Body Collision Avoidance", 2011), the robotics baseline: a local policy
// (core/local_policy.hpp), not a search of F.
//
// Each active robot, in each of `sub_steps` sub-steps of a world step, takes the
// permitted velocity closest to its preferred one (toward its predicted goal, at the
// speed that reaches it by the end of the step, at most v) under ORCA's constraints
// (algorithms/orca_lp.hpp):
// - each active teammate within `neighbour_distance`: the reciprocal half-plane of the
//   velocity obstacle of two discs of radius r + margin/2 over `time_horizon` steps,
//   half of the avoidance taken by each robot; a teammate's velocity is its last
//   displacement (in the first sub-step, the last world step's);
// - each box the robot senses: the velocity obstacle of the box as a square inflated by
//   r + margin, moving at its predicted velocity (eq. (1)-(2)) over
//   `time_horizon_boxes` steps, the whole avoidance taken by the robot, since a box
//   does not react;
// - the walls, as hard constraints: the centre stays in [r, W - r]^2.
// When the constraints leave no velocity, the 3-D least-penetration program picks one
// (the walls still hard). The step's move is the sum of the sub-steps' moves, so it is
// at most v long; the world executes it as one straight segment.
#include <string>
#include <vector>

#include "algorithms/registry.hpp"
#include "core/local_policy.hpp"

namespace swarmbench {

struct OrcaSettings {
  double time_horizon = 2.0;        // steps, for teammates; tuned (orca-sweep): 5 under world rules 2
  double time_horizon_boxes = 4.0;  // steps, for boxes
  int sub_steps = 1;
  double neighbour_distance = 80.0;
  double margin = 1.0;  // added to every combined radius; tuned: 0.5 under world rules 2
};

class OrcaPlanner final : public LocalPolicy {
 public:
  explicit OrcaPlanner(OrcaSettings settings) : s_(settings) {}
  std::string name() const override { return "orca"; }
  std::vector<Vec2> next_positions(const Knowledge& knowledge, const WorldConfig& config) override;
  ParamValues parameters() const override;

  // Robot-sub-steps whose constraints left no velocity (the 3-D program chose one).
  long long fallbacks() const { return fallbacks_; }

 private:
  OrcaSettings s_;
  std::vector<Vec2> previous_;  // the team's positions a step ago
  long long fallbacks_ = 0;
};

const ParamDeclaration<OrcaSettings>& orca_params();
AlgorithmInfo orca_info();

}  // namespace swarmbench
