// ORCA's linear programs (algorithms/orca_lp.hpp) on constructed half-planes, and on
// random ones against a brute-force search of the speed disc.
#include "algorithms/orca_lp.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/random.hpp"

namespace swarmbench::orca {
namespace {

// The half-plane of velocities with n . v >= c (n a unit normal).
HalfPlane at_least(const Vec2& n, double c) { return {c * n, Vec2(n.y(), -n.x())}; }

TEST(OrcaLp, WithoutConstraintsThePreferredVelocityClippedToTheSpeed) {
  EXPECT_TRUE(solve_velocity({}, 2.0, Vec2(1.0, 1.0)).velocity.isApprox(Vec2(1.0, 1.0)));
  EXPECT_TRUE(solve_velocity({}, 2.0, Vec2(3.0, 4.0)).velocity.isApprox(Vec2(1.2, 1.6)));
}

TEST(OrcaLp, AHalfPlaneMovesTheOptimumOntoItsLine) {
  // x >= 1 with preferred (0, 0.5): the closest permitted velocity is (1, 0.5).
  const std::vector<HalfPlane> lines{at_least(Vec2(1.0, 0.0), 1.0)};
  EXPECT_LE(violation(lines[0], Vec2(2.0, 0.0)), 0.0);
  EXPECT_GT(violation(lines[0], Vec2(0.0, 0.0)), 0.0);
  const Solution s = solve_velocity(lines, 3.0, Vec2(0.0, 0.5));
  EXPECT_EQ(s.failed, lines.size());
  EXPECT_NEAR(s.velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.velocity.y(), 0.5, 1e-12);
  // Two half-planes, x >= 1 and y >= 1: the corner.
  const Solution corner = solve_velocity({at_least(Vec2(1.0, 0.0), 1.0), at_least(Vec2(0.0, 1.0), 1.0)}, 3.0, Vec2::Zero());
  EXPECT_NEAR(corner.velocity.x(), 1.0, 1e-12);
  EXPECT_NEAR(corner.velocity.y(), 1.0, 1e-12);
}

TEST(OrcaLp, NoRoomFallsBackToTheLeastPenetration) {
  // x >= 1 and x <= -1 leave nothing; the least penetration is x = 0 (1 into each).
  const std::vector<HalfPlane> lines{at_least(Vec2(1.0, 0.0), 1.0), at_least(Vec2(-1.0, 0.0), 1.0)};
  const Solution s = solve_velocity(lines, 3.0, Vec2(2.0, 0.0));
  EXPECT_LT(s.failed, lines.size());
  const Vec2 v = permitted_velocity(lines, 0, 3.0, Vec2(2.0, 0.0));
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_NEAR(std::max(violation(lines[0], v), violation(lines[1], v)), 1.0, 1e-9);
  // A half-plane beyond the speed disc (x >= 5, speed 3): as far toward it as the disc allows.
  const Vec2 w = permitted_velocity({at_least(Vec2(1.0, 0.0), 5.0)}, 0, 3.0, Vec2::Zero());
  EXPECT_NEAR(w.x(), 3.0, 1e-9);
  EXPECT_NEAR(w.y(), 0.0, 1e-9);
}

// The best value over a fine polar grid of the disc: the optimum's distance (feasible)
// or the least largest violation (infeasible), for comparison.
struct Brute {
  bool feasible = false;
  double best = INFINITY;
};
Brute brute(const std::vector<HalfPlane>& lines, double speed, const Vec2& preferred) {
  Brute b;
  double least = INFINITY;  // the least largest violation, for the infeasible case
  for (int ri = 0; ri <= 200; ++ri) {
    for (int ai = 0; ai < 480; ++ai) {
      const double r = speed * ri / 200.0;
      const double a = 2.0 * M_PI * ai / 480.0;
      const Vec2 v(r * std::cos(a), r * std::sin(a));
      double worst = -INFINITY;
      for (const auto& h : lines) worst = std::max(worst, violation(h, v));
      least = std::min(least, worst);
      if (worst <= 0.0) {
        b.feasible = true;
        b.best = std::min(b.best, (v - preferred).norm());
      }
    }
  }
  if (!b.feasible) b.best = least;
  return b;
}

TEST(OrcaLp, MatchesABruteForceSearchOnRandomHalfPlanes) {
  Rng rng(5);
  const double speed = 2.0;
  const double grid = speed * 2.0 * M_PI / 480.0 + speed / 200.0;  // the grid's spacing, roughly
  int feasible = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<HalfPlane> lines;
    const int count = 1 + static_cast<int>(rng.uniform() * 5.0);
    for (int k = 0; k < count; ++k) {
      const double a = 2.0 * M_PI * rng.uniform();
      lines.push_back(at_least(Vec2(std::cos(a), std::sin(a)), -1.5 + 3.0 * rng.uniform()));
    }
    const Vec2 preferred(-2.0 + 4.0 * rng.uniform(), -2.0 + 4.0 * rng.uniform());
    const Brute b = brute(lines, speed, preferred);
    const Vec2 v = permitted_velocity(lines, 0, speed, preferred);
    EXPECT_LE(v.norm(), speed + 1e-9);
    double worst = -INFINITY;
    for (const auto& h : lines) worst = std::max(worst, violation(h, v));
    if (b.feasible) {
      ++feasible;
      EXPECT_LE(worst, 1e-9) << "trial " << trial;
      EXPECT_LE((v - preferred).norm(), b.best + 1e-9) << "trial " << trial;  // at least as close as any grid point
      EXPECT_GE((v - preferred).norm(), b.best - grid) << "trial " << trial;
    } else {
      ++infeasible;
      EXPECT_LE(worst, b.best + 1e-9) << "trial " << trial;  // no more penetration than any grid point
    }
  }
  EXPECT_GE(feasible, 15);  // both kinds occur
  EXPECT_GE(infeasible, 5);
}

}  // namespace
}  // namespace swarmbench::orca
