#include "algorithms/orca.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "algorithms/orca_lp.hpp"

namespace swarmbench {
namespace {

using orca::HalfPlane;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The velocities v with (v - point) . n >= 0.
HalfPlane with_normal(const Vec2& point, const Vec2& n) { return {point, Vec2(n.y(), -n.x())}; }

// The reciprocal ORCA half-plane of a robot at velocity `vel` against a teammate at
// relative position `rel` and velocity `other` (discs, combined radius `radius`), as in
// the paper: u is the smallest change of the relative velocity that leaves the velocity
// obstacle truncated at `tau`, each robot taking half; in contact, the truncation is at
// the sub-step `dt`.
HalfPlane reciprocal(const Vec2& vel, const Vec2& other, const Vec2& rel, double radius, double tau, double dt) {
  const Vec2 relative_velocity = vel - other;
  const double dist_sq = rel.squaredNorm();
  const double r_sq = radius * radius;
  Vec2 direction;
  Vec2 u;
  if (dist_sq > r_sq) {
    const Vec2 w = relative_velocity - rel / tau;
    const double w_sq = w.squaredNorm();
    const double dot = w.dot(rel);
    if (dot < 0.0 && dot * dot > r_sq * w_sq) {  // the cut-off circle is nearest
      const double length = std::sqrt(w_sq);
      const Vec2 unit = w / length;
      direction = Vec2(unit.y(), -unit.x());
      u = (radius / tau - length) * unit;
    } else {  // a leg is nearest
      const double leg = std::sqrt(dist_sq - r_sq);
      if (cross(rel, w) > 0.0) {
        direction = Vec2(rel.x() * leg - rel.y() * radius, rel.x() * radius + rel.y() * leg) / dist_sq;
      } else {
        direction = -Vec2(rel.x() * leg + rel.y() * radius, -rel.x() * radius + rel.y() * leg) / dist_sq;
      }
      u = relative_velocity.dot(direction) * direction - relative_velocity;
    }
  } else {
    const Vec2 w = relative_velocity - rel / dt;
    const double length = w.norm();
    const Vec2 unit = length > 0.0 ? Vec2(w / length) : (rel.norm() > 0.0 ? Vec2(-rel.normalized()) : Vec2(1.0, 0.0));
    direction = Vec2(unit.y(), -unit.x());
    u = (radius / dt - length) * unit;
  }
  return {vel + 0.5 * u, direction};
}

// The square of half-side `half` centred at `center`, inflated by `radius`, as a
// counter-clockwise polygon that contains it: each rounded corner by `arc` edges whose
// vertices lie at radius / cos(pi / (4 arc)), so each edge touches the true arc.
std::vector<Vec2> rounded_square(const Vec2& center, double half, double radius, int arc = 4) {
  const double step = 0.5 * M_PI / arc;
  const double out = radius / std::cos(0.5 * step);
  const Vec2 corners[4] = {Vec2(half, half), Vec2(-half, half), Vec2(-half, -half), Vec2(half, -half)};
  std::vector<Vec2> p;
  for (int c = 0; c < 4; ++c) {
    for (int j = 0; j <= arc; ++j) {
      const double a = c * 0.5 * M_PI + j * step;
      p.push_back(center + corners[c] + out * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return p;
}

struct Nearest {
  Vec2 point = Vec2::Zero();
  Vec2 normal = Vec2::Zero();  // outward, of the set whose boundary it is on
  double distance = std::numeric_limits<double>::infinity();
};

void consider(Nearest& best, const Vec2& w, const Vec2& q, const Vec2& normal) {
  const double d = (w - q).norm();
  if (d < best.distance) best = {q, normal, d};
}

// The nearest point to w on segment a-b, whose outward normal is n.
void consider_segment(Nearest& best, const Vec2& w, const Vec2& a, const Vec2& b, const Vec2& n) {
  const Vec2 e = b - a;
  const double t = std::clamp((w - a).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
  consider(best, w, a + t * e, n);
}

Vec2 outward_normal(const Vec2& a, const Vec2& b) {  // of a counter-clockwise edge
  const Vec2 e = (b - a).normalized();
  return Vec2(e.y(), -e.x());
}

// The half-plane that keeps a robot at velocity `vel` out of the convex polygon `p`
// (relative to the robot, counter-clockwise) moving at `box_velocity`, over `tau`, the
// whole avoidance on the robot. The truncated velocity obstacle, the union of p / t
// for 0 < t <= tau, is convex: its boundary is two legs (rays from the origin tangent
// to p, from p / tau on) and the chain of p / tau that faces the origin. u moves the
// relative velocity to the nearest boundary point. In contact (the origin in p), the
// obstacle is p / dt: the robot must be out at the end of the sub-step.
HalfPlane box_obstacle(const std::vector<Vec2>& p, const Vec2& vel, const Vec2& box_velocity, double tau, double dt) {
  const Vec2 w = vel - box_velocity;
  const std::size_t n = p.size();
  bool contact = true;
  for (std::size_t k = 0; k < n; ++k) contact = contact && cross(p[(k + 1) % n] - p[k], -p[k]) >= 0.0;
  Nearest best;
  if (contact) {
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = p[k] / dt;
      const Vec2 b = p[(k + 1) % n] / dt;
      consider_segment(best, w, a, b, outward_normal(a, b));
    }
  } else {
    std::size_t left = 0;
    std::size_t right = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (cross(p[left], p[k]) > 0.0) left = k;    // p[k] further counter-clockwise
      if (cross(p[right], p[k]) < 0.0) right = k;  // p[k] further clockwise
    }
    for (const std::size_t k : {left, right}) {
      const Vec2 d = p[k].normalized();
      const Vec2 start = p[k] / tau;
      const Vec2 normal = k == left ? Vec2(-d.y(), d.x()) : Vec2(d.y(), -d.x());
      consider(best, w, start + std::max(0.0, (w - start).dot(d)) * d, normal);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = p[k] / tau;
      const Vec2 b = p[(k + 1) % n] / tau;
      const Vec2 normal = outward_normal(a, b);
      if (normal.dot(a) < 0.0) consider_segment(best, w, a, b, normal);  // faces the origin
    }
  }
  const Vec2 u = best.point - w;
  const bool outside = (w - best.point).dot(best.normal) > 0.0;
  Vec2 normal = best.normal;
  if (u.norm() > 1e-12) normal = outside ? Vec2(-u.normalized()) : Vec2(u.normalized());
  return with_normal(vel + u, normal);
}

}  // namespace

std::vector<Vec2> OrcaPlanner::next_positions(const Knowledge& k, const WorldConfig& config) {
  const std::size_t n = k.robots.size();
  const double v = config.robot_speed;
  const double r = config.robot_radius;
  const double w = config.width;
  const double dt = 1.0 / s_.sub_steps;
  std::vector<Vec2> position = k.robots;
  std::vector<Vec2> velocity(n, Vec2::Zero());
  if (previous_.size() == n) {
    for (std::size_t i = 0; i < n; ++i) velocity[i] = k.robots[i] - previous_[i];
  }
  std::vector<HalfPlane> lines;
  std::vector<Vec2> chosen(n, Vec2::Zero());
  for (int s = 0; s < s_.sub_steps; ++s) {
    const double remaining = 1.0 - s * dt;
    for (std::size_t i = 0; i < n; ++i) {
      if (k.active[i] == 0) continue;
      const Vec2& p = position[i];
      lines.clear();
      // Walls, hard: the centre stays in [r, W - r]^2 at the end of the sub-step.
      lines.push_back(with_normal(Vec2((r - p.x()) / dt, 0.0), Vec2(1.0, 0.0)));
      lines.push_back(with_normal(Vec2((w - r - p.x()) / dt, 0.0), Vec2(-1.0, 0.0)));
      lines.push_back(with_normal(Vec2(0.0, (r - p.y()) / dt), Vec2(0.0, 1.0)));
      lines.push_back(with_normal(Vec2(0.0, (w - r - p.y()) / dt), Vec2(0.0, -1.0)));
      const std::size_t hard = lines.size();
      for (const ObservedBox& b : k.visible[i]) {
        const Vec2 box_velocity = b.next.center() - b.now.center();
        const Vec2 center = b.now.center() + (s * dt) * box_velocity - p;
        const double half = 0.5 * (b.now.hi.x() - b.now.lo.x());
        lines.push_back(box_obstacle(rounded_square(center, half, r + s_.margin), velocity[i], box_velocity,
                                     s_.time_horizon_boxes, dt));
      }
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || k.active[j] == 0) continue;
        const Vec2 rel = position[j] - p;
        if (rel.norm() > s_.neighbour_distance) continue;
        lines.push_back(reciprocal(velocity[i], velocity[j], rel, 2.0 * r + s_.margin, s_.time_horizon, dt));
      }
      const Vec2 to_goal = k.goals_next[i] - p;
      const double distance = to_goal.norm();
      const Vec2 preferred = distance > 0.0 ? Vec2(std::min(v, distance / remaining) * to_goal / distance)
                                            : Vec2(Vec2::Zero());
      const orca::Solution first = orca::solve_velocity(lines, v, preferred);
      if (first.failed == lines.size()) {
        chosen[i] = first.velocity;
      } else {
        ++fallbacks_;
        chosen[i] = orca::least_penetration(lines, hard, first.failed, v, first.velocity);
      }
      if (chosen[i].norm() > v) chosen[i] *= v / chosen[i].norm();  // rounding only
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (k.active[i] == 0) continue;
      position[i] += dt * chosen[i];
      velocity[i] = chosen[i];
    }
  }
  previous_ = k.robots;
  return position;
}

const ParamDeclaration<OrcaSettings>& orca_params() {
  using S = OrcaSettings;
  static const auto d =
      ParamDeclaration<S>()
          .real("time_horizon", &S::time_horizon, Range::open_closed(0, 50),
                "steps ahead a teammate's velocity obstacle reaches")
          .real("time_horizon_boxes", &S::time_horizon_boxes, Range::open_closed(0, 50),
                "steps ahead a box's velocity obstacle reaches")
          .integer("sub_steps", &S::sub_steps, Range::closed(1, 64),
                   "ORCA updates per world step (the world executes their sum as one straight move)")
          .real("neighbour_distance", &S::neighbour_distance, Range::closed(0, 10000),
                "teammates farther than this are ignored")
          .real("margin", &S::margin, Range::closed(0, 50), "added to every combined radius");
  return d;
}

ParamValues OrcaPlanner::parameters() const { return orca_params().read(s_); }

AlgorithmInfo orca_info() {
  return policy<OrcaPlanner>("orca",
                             "ORCA (van den Berg et al. 2011): reciprocal avoidance of teammates, boxes as moving "
                             "non-reactive obstacles; a local policy, no search of F",
                             orca_params());
}

}  // namespace swarmbench
