// The culled StepProblem against the unculled reference (tests/reference/): F's terms and
// the screen's culprits must be equal bit for bit on random candidates, on paper problems
// 1 to 25 and on constant-density worlds up to n = 400, centralized and decentralized,
// several steps into an episode (moving predictions, filled global lists, captures), at
// numerics 1 and 2; and F after the screen (positions from the screen's table) equals F
// before it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "core/step_problem.hpp"
#include "scenarios/paper_problems.hpp"
#include "tests/reference/reference_step_problem.hpp"
#include "tests/reference/walked_step.hpp"

namespace swarmbench {
namespace {

// How often each kind of answer came up, so that equality is not tested on trivia.
struct Seen {
  long candidates = 0;
  long hard = 0;
  long soft = 0;
  long tabu = 0;
};

// Random offsets: half uniform on [-pi, pi], half near 0 (towards the goal, where
// teammates and predicted goals crowd).
Eigen::VectorXd candidate(Rng& rng, Eigen::Index d) {
  Eigen::VectorXd x(d);
  const bool near = rng.uniform() < 0.5;
  for (Eigen::Index s = 0; s < d; ++s) {
    x(s) = near ? std::clamp(0.3 * rng.normal(), -std::numbers::pi, std::numbers::pi)
                : rng.uniform(-std::numbers::pi, std::numbers::pi);
  }
  return x;
}

void expect_same(const StepProblem& p, const Eigen::VectorXd& x, Seen& seen) {
  const FitnessTerms got = p.terms(x);
  const FitnessTerms want = reference::terms(p.input(), x);
  ASSERT_EQ(got.distance, want.distance);
  ASSERT_EQ(got.hard_count, want.hard_count);
  ASSERT_EQ(got.hard_depth, want.hard_depth);
  ASSERT_EQ(got.soft_hits, want.soft_hits);
  ASSERT_EQ(got.fitness, want.fitness);
  Eigen::VectorXd f(1);
  p.evaluate(x, f);
  ASSERT_EQ(f(0), want.fitness);
  ++seen.candidates;
  seen.hard += want.hard_count > 0 ? 1 : 0;
  seen.soft += want.soft_hits > 0 ? 1 : 0;
  for (const ScreenScope scope : {ScreenScope::hard, ScreenScope::hard_and_soft}) {
    std::vector<std::uint8_t> got_c;
    std::vector<std::uint8_t> want_c;
    const bool want_tabu = reference::is_tabu(p.input(), x, &want_c, scope);
    ASSERT_EQ(p.is_tabu(x, &got_c, scope), want_tabu);
    ASSERT_EQ(got_c, want_c);
    ASSERT_EQ(p.is_tabu(x, nullptr, scope), want_tabu);
    seen.tabu += want_tabu ? 1 : 0;
    // After a redraw of the culprits, rechecking only them gives the full answer.
    if (!want_tabu) continue;
    Eigen::VectorXd y = x;
    Rng rng(static_cast<std::uint64_t>(seen.candidates));
    for (Eigen::Index s = 0; s < y.size(); ++s) {
      if (want_c[static_cast<std::size_t>(s)] != 0) y(s) = rng.uniform(-std::numbers::pi, std::numbers::pi);
    }
    std::vector<std::uint8_t> full;
    std::vector<std::uint8_t> partial;
    const bool full_tabu = reference::is_tabu(p.input(), y, &full, scope);
    ASSERT_EQ(p.is_tabu_after_redraw(y, want_c, &partial, scope), full_tabu);
    ASSERT_EQ(partial, full);
    // y's redrawn robots were screened last, its others with x: F takes them all from
    // the table now.
    ASSERT_EQ(p.terms(y).fitness, reference::terms(p.input(), y).fitness);
  }
  ASSERT_EQ(p.terms(x).fitness, want.fitness);  // x screened: its positions from the table
}

// Walks a world for `steps` steps and checks `candidates` random candidates at every
// `every`-th step: centralized, then one robot at a time with the earlier ones decided.
Seen check_world(World world, int steps, int every, int candidates, int decentralized_robots,
                 Numerics numerics) {
  Seen seen;
  reference::WalkedStep walk(std::move(world));
  for (int t = 0; t < steps && !walk.world().finished(); ++t, walk.advance()) {
    if (t % every != 0) continue;
    const std::vector<int> active = walk.active();
    const StepProblem central = walk.problem(active, {}, numerics);
    for (int c = 0; c < candidates; ++c) {
      expect_same(central, candidate(walk.rng(), central.dimension()), seen);
      if (::testing::Test::HasFatalFailure()) return seen;
    }
    for (int r = 0; r < std::min<int>(decentralized_robots, static_cast<int>(active.size())); ++r) {
      std::vector<Vec2> fixed = walk.knowledge().robots;
      for (int j = 0; j < r; ++j) fixed[active[j]] = walk.planned()[active[j]];
      const StepProblem one = walk.problem({active[r]}, fixed, numerics);
      for (int c = 0; c < candidates; ++c) {
        expect_same(one, candidate(walk.rng(), 1), seen);
        if (::testing::Test::HasFatalFailure()) return seen;
      }
    }
  }
  return seen;
}

void expect_informative(const Seen& seen) {
  // Every kind of answer came up often enough to make the equality mean something.
  EXPECT_GT(seen.hard, seen.candidates / 50) << seen.candidates;
  EXPECT_GT(seen.soft, seen.candidates / 200) << seen.candidates;
  EXPECT_GT(seen.tabu, seen.candidates / 50) << seen.candidates;
}

class StepProblemCulling : public ::testing::TestWithParam<Numerics> {};

TEST_P(StepProblemCulling, EqualsTheReferenceOnThePaperProblems) {
  Seen all;
  for (int problem = 1; problem <= paper_problem_count; ++problem) {
    const Seen s = check_world(seeded_world(paper_problem(problem), 3, problem, 1), 40, 4, 12, 5, GetParam());
    ASSERT_FALSE(HasFatalFailure()) << "problem " << problem;
    all.candidates += s.candidates;
    all.hard += s.hard;
    all.soft += s.soft;
    all.tabu += s.tabu;
  }
  expect_informative(all);
  std::printf("paper: %ld candidates, %ld hard, %ld soft, %ld tabu\n", all.candidates, all.hard, all.soft, all.tabu);
}

TEST_P(StepProblemCulling, EqualsTheReferenceOnDenseWorldsUpTo400Robots) {
  for (const int n : {100, 400}) {
    const Seen s = check_world(reference::dense_world(n, 5), n == 400 ? 9 : 20, n == 400 ? 4 : 5, 3, 8, GetParam());
    ASSERT_FALSE(HasFatalFailure()) << n << " robots";
    expect_informative(s);
    std::printf("%d robots: %ld candidates, %ld hard, %ld soft, %ld tabu\n", n, s.candidates, s.hard, s.soft, s.tabu);
  }
}

INSTANTIATE_TEST_SUITE_P(Numerics, StepProblemCulling, ::testing::Values(Numerics::v1, Numerics::v2),
                         [](const auto& tested) { return "v" + std::to_string(static_cast<int>(tested.param)); });

}  // namespace
}  // namespace swarmbench
