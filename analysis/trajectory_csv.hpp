#pragma once
// An episode as a long-format CSV, complete enough to audit the run on its own: a first
// line "# swarmbench trajectory: width=.. robot_radius=.. speed=.. horizon=.." and then
// one row per (t, kind, id) with columns
//   t,kind,id,x,y,captured,vx,vy,side,heading,delta,to_x,to_y,event,other
// kind robot: position, captured, and the decision of step t -> t+1 (heading, delta and
//   the proposed position to_x, to_y; empty after the last step or once captured);
// kind goal: position, captured, velocity; kind box: centre, velocity, side;
// kind collision: t is the step t+1 at which it happened, id the robot (the lower one
//   of a pair), event its kind (box_blocked, box_swept, robot, wall), other the box,
//   the other robot, or -1 for a wall.
// Numbers are written in their shortest exact (round-trip) form, so equal episodes give
// byte-identical files. docs/results.md documents every column.
#include <ostream>

#include "core/recording.hpp"

namespace swarmbench {

void write_trajectory_csv(const Recording& recording, std::ostream& out);

}  // namespace swarmbench
