#include "algorithms/orca_lp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmbench::orca {
namespace {

constexpr double eps = 1e-9;

double det(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The 1-D program on line i: the point of line i inside the disc and left of lines
// [0, i) closest to `preferred` (or, with `direction`, farthest along it). False when
// that part of the line is empty.
bool on_line(const std::vector<HalfPlane>& lines, std::size_t i, double speed, const Vec2& preferred, bool direction,
             Vec2& out) {
  const HalfPlane& h = lines[i];
  const double dot = h.point.dot(h.direction);
  const double disc = dot * dot + speed * speed - h.point.squaredNorm();
  if (disc < 0.0) return false;  // the line misses the speed disc
  const double root = std::sqrt(disc);
  double lo = -dot - root;
  double hi = -dot + root;
  for (std::size_t j = 0; j < i; ++j) {
    const double denominator = det(h.direction, lines[j].direction);
    const double numerator = det(lines[j].direction, h.point - lines[j].point);
    if (std::fabs(denominator) <= eps) {  // parallel lines
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      hi = std::min(hi, t);  // line j bounds line i on the right
    } else {
      lo = std::max(lo, t);
    }
    if (lo > hi) return false;
  }
  double t = 0.0;
  if (direction) {
    t = preferred.dot(h.direction) > 0.0 ? hi : lo;
  } else {
    t = std::clamp(h.direction.dot(preferred - h.point), lo, hi);
  }
  out = h.point + t * h.direction;
  return true;
}

// The 2-D program over lines [0, n), optimising distance to `preferred` or, with
// `direction`, the extent along the unit vector `preferred`.
Solution two_d(const std::vector<HalfPlane>& lines, std::size_t n, double speed, const Vec2& preferred,
               bool direction) {
  Solution s;
  if (direction) {
    s.velocity = preferred * speed;
  } else if (preferred.squaredNorm() > speed * speed) {
    s.velocity = preferred.normalized() * speed;
  } else {
    s.velocity = preferred;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (det(lines[i].direction, lines[i].point - s.velocity) > 0.0) {  // the optimum breaks line i
      const Vec2 previous = s.velocity;
      if (!on_line(lines, i, speed, preferred, direction, s.velocity)) {
        s.velocity = previous;
        s.failed = i;
        return s;
      }
    }
  }
  s.failed = lines.size();
  return s;
}

}  // namespace

double violation(const HalfPlane& h, const Vec2& v) { return det(h.direction, h.point - v); }

Solution solve_velocity(const std::vector<HalfPlane>& lines, double speed, const Vec2& preferred) {
  return two_d(lines, lines.size(), speed, preferred, false);
}

Vec2 least_penetration(const std::vector<HalfPlane>& lines, std::size_t hard, std::size_t begin, double speed,
                       const Vec2& from) {
  Vec2 v = from;
  double distance = 0.0;  // the largest violation so far among relaxed lines
  for (std::size_t i = std::max(begin, hard); i < lines.size(); ++i) {
    if (violation(lines[i], v) <= distance) continue;
    // The lines that bound the penetration: the hard ones as they are, and for each
    // relaxed line j < i the bisector of i and j (where both are violated equally).
    std::vector<HalfPlane> projected(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      HalfPlane p;
      const double d = det(lines[i].direction, lines[j].direction);
      if (std::fabs(d) <= eps) {
        if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;  // same direction: j adds nothing
        p.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        p.point = lines[i].point +
                  (det(lines[j].direction, lines[i].point - lines[j].point) / d) * lines[i].direction;
      }
      p.direction = (lines[j].direction - lines[i].direction).normalized();
      projected.push_back(p);
    }
    // Go as far as possible into line i's permitted side.
    const Vec2 inward(-lines[i].direction.y(), lines[i].direction.x());
    const Solution s = two_d(projected, projected.size(), speed, inward, true);
    if (s.failed == projected.size()) v = s.velocity;  // else keep v: rounding can fail only marginally
    distance = violation(lines[i], v);
  }
  return v;
}

Vec2 permitted_velocity(const std::vector<HalfPlane>& lines, std::size_t hard, double speed, const Vec2& preferred) {
  const Solution s = solve_velocity(lines, speed, preferred);
  if (s.failed == lines.size()) return s.velocity;
  return least_penetration(lines, hard, s.failed, speed, s.velocity);
}

}  // namespace swarmbench::orca
