#pragma once
// Plane geometry on Eigen: points, discs, axis-aligned boxes, the distances the world
// and the step problem need, and reflection off the walls of a square workspace.
// All functions are pure and thread-safe.
#include <Eigen/Core>

namespace swarmbench {

using Vec2 = Eigen::Vector2d;

struct Disc {
  Vec2 center;
  double radius = 0.0;
};

// Axis-aligned box given by its corners, lo <= hi componentwise.
struct Box {
  Vec2 lo;
  Vec2 hi;

  static Box square(const Vec2& center, double side);
  Vec2 center() const { return 0.5 * (lo + hi); }
  Box translated(const Vec2& d) const { return {lo + d, hi + d}; }
  Box inflated(double by) const { return {lo.array() - by, hi.array() + by}; }
  bool contains(const Vec2& p) const;
};

// Euclidean distance from p to the solid box (0 inside).
double point_box_distance(const Vec2& p, const Box& box);
// Signed: positive outside, minus the depth to the nearest face inside.
double signed_point_box_distance(const Vec2& p, const Box& box);
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);
// True when the segment a-b meets the solid box (slab test).
bool segment_intersects_box(const Vec2& a, const Vec2& b, const Box& box);
// Distance from segment a-b to the solid box; 0 when they meet.
double segment_box_distance(const Vec2& a, const Vec2& b, const Box& box);
// Distance from segment a-b to the solid disc; 0 when they meet.
double segment_disc_distance(const Vec2& a, const Vec2& b, const Disc& disc);
// The least signed distance (signed_point_box_distance) along segment a-b: inside the
// box, the signed distance is a maximum of four affine functions of the position, so its
// least value is at an end of the part inside or where two of them cross.
double min_signed_segment_box_distance(const Vec2& a, const Vec2& b, const Box& box);
// The sign of the rate at which the signed distance to the box changes as p moves along
// d (the one-sided directional derivative at p): negative when the move goes deeper.
// The signed distance is convex, so a zero or positive slope at p means it never falls
// below its value at p anywhere along p + s d, s >= 0.
double signed_distance_slope(const Vec2& p, const Box& box, const Vec2& d);

// Swept tests, exact for straight-line motion over one step (s in [0, 1]):
// the closest approach of two points moving a0 -> a1 and b0 -> b1 at once,
// min_s ||(a0 + s (a1 - a0)) - (b0 + s (b1 - b0))||;
double closest_approach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);
// the distance between a point moving p0 -> p1 and a box translating from `before` to
// `after` (the same box moved), measured along the point's path relative to the box.
double swept_box_distance(const Vec2& p0, const Vec2& p1, const Box& before, const Box& after);

// Heading of the vector from `from` to `to`, in (-pi, pi]; 0 for equal points.
double bearing(const Vec2& from, const Vec2& to);
// p + speed * (cos heading, sin heading): the paper's eq. (3) with dt = 1.
Vec2 step_along(const Vec2& p, double heading, double speed);

// One step of constant-velocity motion of a point kept in [lo, hi] on both axes:
// position and velocity are mirrored at each wall crossed (elastic reflection).
void reflect_step(Vec2& position, Vec2& velocity, double lo, double hi);

}  // namespace swarmbench
