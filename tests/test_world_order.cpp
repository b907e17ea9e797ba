// The world's outcome does not depend on the order of the robots or of the boxes:
// random crowded worlds are stepped twice, once with both orders permuted, and every
// position, capture and collision must agree up to the permutation.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "core/world.hpp"

namespace swarmbench {
namespace {

using Event = std::tuple<int, int, int, int, bool>;  // robot, kind, other, step, blocked

std::vector<int> permutation(int n, Rng& rng, bool reversed) {
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  if (reversed) {
    std::reverse(p.begin(), p.end());
  } else {
    for (int i = n - 1; i > 0; --i) std::swap(p[i], p[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  }
  return p;
}

// Events in the original indices: perm[k] is the original index of the k-th robot (box).
std::vector<Event> original(const std::vector<Collision>& cs, const std::vector<int>& robots,
                            const std::vector<int>& boxes) {
  std::vector<Event> out;
  for (const Collision& c : cs) {
    int robot = robots[c.robot];
    int other = c.other;
    if (c.kind == CollisionKind::robot) {
      other = robots[c.other];
      if (other < robot) std::swap(robot, other);
    } else if (c.is_box()) {
      other = boxes[c.other];
    }
    out.emplace_back(robot, static_cast<int>(c.kind), other, c.step, c.blocked);
  }
  std::sort(out.begin(), out.end());
  return out;
}

WorldState random_state(const WorldConfig& c, int n, int m, Rng& rng) {
  WorldState s;
  while (static_cast<int>(s.robots.size()) < n) {
    const Vec2 p(rng.uniform(c.robot_radius, c.width - c.robot_radius), rng.uniform(c.robot_radius, c.width - c.robot_radius));
    const bool apart = std::all_of(s.robots.begin(), s.robots.end(),
                                   [&](const Vec2& q) { return (p - q).norm() >= 2.0 * c.robot_radius; });
    if (!apart) continue;
    s.robots.push_back(p);
    s.goals.push_back({Vec2(rng.uniform(0, c.width), rng.uniform(0, c.width)), Vec2::Zero()});
  }
  s.captured.assign(static_cast<std::size_t>(n), 0);
  for (int b = 0; b < m; ++b) {
    const double side = rng.uniform(10, 30);
    const double angle = rng.uniform(0, 6.283185307179586);
    const double speed = rng.uniform(0, c.robot_speed);
    s.boxes.push_back({Vec2(rng.uniform(side / 2, c.width - side / 2), rng.uniform(side / 2, c.width - side / 2)), side,
                       speed * Vec2(std::cos(angle), std::sin(angle))});
  }
  return s;
}

template <typename T>
std::vector<T> permuted(const std::vector<T>& v, const std::vector<int>& p) {
  std::vector<T> out;
  for (const int k : p) out.push_back(v[static_cast<std::size_t>(k)]);
  return out;
}

TEST(WorldOrder, OutcomesDoNotDependOnTheOrderOfRobotsOrBoxes) {
  WorldConfig config;
  config.width = 120.0;  // 10 robots and 6 boxes in it: conflicts and contacts every step
  int robot_events = 0;
  int box_events = 0;
  int steps = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Rng rng(seed);
    const int n = 10;
    const int m = 6;
    WorldState s = random_state(config, n, m, rng);
    const std::vector<int> rp = permutation(n, rng, seed % 2 == 0);
    const std::vector<int> bp = permutation(m, rng, seed % 3 == 0);
    WorldState t = s;
    t.robots = permuted(s.robots, rp);
    t.goals = permuted(s.goals, rp);
    t.captured = permuted(s.captured, rp);
    t.boxes = permuted(s.boxes, bp);
    World a(config, s);
    World b(config, t);
    std::vector<int> identity_n(static_cast<std::size_t>(n));
    std::vector<int> identity_m(static_cast<std::size_t>(m));
    std::iota(identity_n.begin(), identity_n.end(), 0);
    std::iota(identity_m.begin(), identity_m.end(), 0);
    const bool blocking = seed % 5 != 0;  // some ghost worlds too
    for (int step = 0; step < 20 && !a.finished(); ++step, ++steps) {
      std::vector<Vec2> move;
      for (int i = 0; i < n; ++i) {
        const double angle = rng.uniform(0, 6.283185307179586);
        const double speed = rng.uniform() < 0.1 ? 0.0 : rng.uniform(0, config.robot_speed);
        move.push_back(a.state().robots[static_cast<std::size_t>(i)] + speed * Vec2(std::cos(angle), std::sin(angle)));
      }
      const auto ea = original(a.advance(move, blocking), identity_n, identity_m);
      const auto eb = original(b.advance(permuted(move, rp), blocking), rp, bp);
      ASSERT_EQ(ea, eb) << "seed " << seed << ", step " << step;
      for (int k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(rp[static_cast<std::size_t>(k)]);
        ASSERT_EQ(a.state().robots[i], b.state().robots[static_cast<std::size_t>(k)]) << "seed " << seed;
        ASSERT_EQ(a.state().captured[i], b.state().captured[static_cast<std::size_t>(k)]) << "seed " << seed;
      }
      for (const Event& e : ea) {
        const auto kind = static_cast<CollisionKind>(std::get<1>(e));
        robot_events += kind == CollisionKind::robot ? 1 : 0;
        box_events += kind == CollisionKind::box_blocked || kind == CollisionKind::box_swept ? 1 : 0;
      }
    }
  }
  // The property is only as strong as the conflicts it saw.
  EXPECT_GT(robot_events, 2000);
  EXPECT_GT(box_events, 5000);
  EXPECT_GT(steps, 5000);
}

}  // namespace
}  // namespace swarmbench
