#include "core/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarmbench {

Box Box::square(const Vec2& center, double side) {
  const Vec2 half = Vec2::Constant(0.5 * side);
  return {center - half, center + half};
}

bool Box::contains(const Vec2& p) const {
  return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
}

namespace {

// Squared distances, so that a minimum over several takes one root (sqrt is monotone and
// correctly rounded: the root of the least is the least root, to the bit).
double point_box_squared(const Vec2& p, const Box& box) { return (p - p.cwiseMax(box.lo).cwiseMin(box.hi)).squaredNorm(); }

// From p to the segment a + s ab, s in [0, 1], ab of squared length len2 > 0.
double point_segment_squared(const Vec2& p, const Vec2& a, const Vec2& ab, double len2) {
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + s * ab)).squaredNorm();
}

}  // namespace

double point_box_distance(const Vec2& p, const Box& box) { return std::sqrt(point_box_squared(p, box)); }

double signed_point_box_distance(const Vec2& p, const Box& box) {
  if (!box.contains(p)) return point_box_distance(p, box);
  const double depth = std::min({p.x() - box.lo.x(), box.hi.x() - p.x(), p.y() - box.lo.y(),
                                 box.hi.y() - p.y()});
  return -depth;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  return std::sqrt(point_segment_squared(p, a, ab, len2));
}

namespace {

// The part [enter, leave] of segment a + s (b - a), s in [0, 1], inside the solid box
// (slab test); false when they do not meet.
bool clip_to_box(const Vec2& a, const Vec2& b, const Box& box, double& enter, double& leave) {
  enter = 0.0;
  leave = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < box.lo[axis] || a[axis] > box.hi[axis]) return false;
      continue;
    }
    double s0 = (box.lo[axis] - a[axis]) / d[axis];
    double s1 = (box.hi[axis] - a[axis]) / d[axis];
    if (s0 > s1) std::swap(s0, s1);
    enter = std::max(enter, s0);
    leave = std::min(leave, s1);
    if (enter > leave) return false;
  }
  return true;
}

}  // namespace

bool segment_intersects_box(const Vec2& a, const Vec2& b, const Box& box) {
  double enter = 0.0;
  double leave = 1.0;
  return clip_to_box(a, b, box, enter, leave);
}

double segment_box_distance(const Vec2& a, const Vec2& b, const Box& box) {
  // An end inside the (closed) box: the slab test would say they meet, without its
  // divisions (rounding is monotone, so an end inside keeps its parameter in the slabs).
  if (box.contains(b) || box.contains(a) || segment_intersects_box(a, b, box)) return 0.0;
  // Disjoint convex sets in the plane: the closest pair has a vertex of one of them.
  // Squared distances, one root at the end.
  double best = std::min(point_box_squared(a, box), point_box_squared(b, box));
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const std::array<Vec2, 4> corners{box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi,
                                    Vec2(box.lo.x(), box.hi.y())};
  if (len2 == 0.0) return std::sqrt(best);  // a point: its distance to the box is all
  const Vec2 n(-ab.y(), ab.x());
  for (const Vec2& c : corners) {
    // A corner whose distance to the segment's line already reaches `best` (with a
    // margin far above rounding) cannot lower it: its division is skipped.
    const double across = n.dot(c - a);
    if (across * across >= best * len2 * (1.0 + 1e-9)) continue;
    best = std::min(best, point_segment_squared(c, a, ab, len2));
  }
  return std::sqrt(best);
}

double segment_disc_distance(const Vec2& a, const Vec2& b, const Disc& disc) {
  return std::max(0.0, point_segment_distance(disc.center, a, b) - disc.radius);
}

double min_signed_segment_box_distance(const Vec2& a, const Vec2& b, const Box& box) {
  double enter = 0.0;
  double leave = 1.0;
  if (!clip_to_box(a, b, box, enter, leave)) return segment_box_distance(a, b, box);
  const Vec2 d = b - a;
  // The four faces' affine functions f_k(s) = -depth_k(a + s d): lo.x - x, x - hi.x, ...
  const std::array<double, 4> at0{box.lo.x() - a.x(), a.x() - box.hi.x(), box.lo.y() - a.y(), a.y() - box.hi.y()};
  const std::array<double, 4> slope{-d.x(), d.x(), -d.y(), d.y()};
  auto value = [&](double s) {
    double v = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < 4; ++k) v = std::max(v, at0[k] + s * slope[k]);
    return v;
  };
  double best = std::min(value(enter), value(leave));
  for (std::size_t j = 0; j < 4; ++j) {
    for (std::size_t k = j + 1; k < 4; ++k) {
      if (slope[j] == slope[k]) continue;
      const double s = (at0[k] - at0[j]) / (slope[j] - slope[k]);
      if (s > enter && s < leave) best = std::min(best, value(s));
    }
  }
  return best;
}

double signed_distance_slope(const Vec2& p, const Box& box, const Vec2& d) {
  if (!box.contains(p)) return (p - p.cwiseMax(box.lo).cwiseMin(box.hi)).dot(d);
  // Inside or on the boundary: the largest rate among the faces nearest to p.
  const std::array<double, 4> depth{p.x() - box.lo.x(), box.hi.x() - p.x(), p.y() - box.lo.y(), box.hi.y() - p.y()};
  const std::array<double, 4> rate{-d.x(), d.x(), -d.y(), d.y()};
  const double nearest = *std::min_element(depth.begin(), depth.end());
  double slope = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 4; ++k) {
    if (depth[k] == nearest) slope = std::max(slope, rate[k]);
  }
  return slope;
}

double closest_approach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  return point_segment_distance(Vec2::Zero(), a0 - b0, a1 - b1);
}

double swept_box_distance(const Vec2& p0, const Vec2& p1, const Box& before, const Box& after) {
  // In the box's frame the box stands at `before` and the point moves from p0 to
  // p1 - (after - before).
  return segment_box_distance(p0, p1 - (after.lo - before.lo), before);
}

double bearing(const Vec2& from, const Vec2& to) {
  const Vec2 d = to - from;
  if (d.x() == 0.0 && d.y() == 0.0) return 0.0;
  return std::atan2(d.y(), d.x());
}

Vec2 step_along(const Vec2& p, double heading, double speed) {
  return p + speed * Vec2(std::cos(heading), std::sin(heading));
}

void reflect_step(Vec2& position, Vec2& velocity, double lo, double hi) {
  position += velocity;
  for (int axis = 0; axis < 2; ++axis) {
    // A loop, not an if: a speed above the corridor's width can cross both walls.
    for (int bounce = 0; bounce < 64; ++bounce) {
      if (position[axis] < lo) {
        position[axis] = 2.0 * lo - position[axis];
      } else if (position[axis] > hi) {
        position[axis] = 2.0 * hi - position[axis];
      } else {
        break;
      }
      velocity[axis] = -velocity[axis];
    }
    position[axis] = std::clamp(position[axis], lo, hi);
  }
}

}  // namespace swarmbench
