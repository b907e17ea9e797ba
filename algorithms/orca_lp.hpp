#pragma once
// The linear programs of ORCA (van den Berg, Guy, Lin, Manocha, "Reciprocal n-Body
// Collision Avoidance", 2011, section 5), written for this project from the paper.
//
// A robot's permitted velocities are the intersection of half-planes (one per
// neighbour's ORCA constraint, one per box's velocity obstacle) and the disc of its
// maximum speed. solve_velocity() finds the permitted velocity closest to the preferred
// one: the 2-D program, solved incrementally (each new half-plane that excludes the
// current optimum moves it onto that half-plane's line, a 1-D program). When the
// half-planes leave no permitted velocity, least_penetration() is the paper's
// fallback, a 3-D program: the velocity in the disc that minimises the largest
// distance by which it violates any of the relaxed half-planes, the first `hard` ones
// kept as hard constraints.
//
// Pure functions of their arguments; no state, safe to call from any thread.
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"

namespace swarmbench::orca {

// The velocities v with det(direction, v - point) >= 0: left of the directed line
// through `point` along `direction` (unit length).
struct HalfPlane {
  Vec2 point;
  Vec2 direction;
};

// Signed distance of v into the forbidden side of h (<= 0: permitted).
double violation(const HalfPlane& h, const Vec2& v);

struct Solution {
  Vec2 velocity = Vec2::Zero();
  // lines.size() when every half-plane holds; otherwise the first one the 2-D program
  // could not satisfy (velocity then holds the optimum of the lines before it).
  std::size_t failed = 0;
};

// The velocity within `speed` of the origin and in every half-plane that is closest to
// `preferred`.
Solution solve_velocity(const std::vector<HalfPlane>& lines, double speed, const Vec2& preferred);

// The 3-D fallback, from the 2-D program's partial solution `from` (failed at line
// `begin`): lines [0, hard) stay hard; the rest are relaxed, the largest violation among
// them minimised. Returns the velocity.
Vec2 least_penetration(const std::vector<HalfPlane>& lines, std::size_t hard, std::size_t begin, double speed,
                       const Vec2& from);

// solve_velocity, falling back to least_penetration when it fails.
Vec2 permitted_velocity(const std::vector<HalfPlane>& lines, std::size_t hard, double speed, const Vec2& preferred);

}  // namespace swarmbench::orca
