#include "tests/reference/reference_geometry.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace swarmbench::reference {
namespace {

// core/geometry.cpp's helpers, copied so they inline here as they did there.
double box_distance(const Vec2& p, const Box& box) { return (p - p.cwiseMax(box.lo).cwiseMin(box.hi)).norm(); }

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

bool intersects(const Vec2& a, const Vec2& b, const Box& box) {
  double enter = 0.0;
  double leave = 1.0;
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

double segment_box_distance(const Vec2& a, const Vec2& b, const Box& box) {
  if (intersects(a, b, box)) return 0.0;
  double best = std::min(box_distance(a, box), box_distance(b, box));
  const std::array<Vec2, 4> corners{box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi,
                                    Vec2(box.lo.x(), box.hi.y())};
  for (const Vec2& c : corners) best = std::min(best, segment_distance(c, a, b));
  return best;
}

}  // namespace swarmbench::reference
