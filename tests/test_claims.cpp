// The claims' verdicts on constructed run sets, where the truth is known: a clear
// difference is supported in its direction and contradicted in the other; no
// difference is inconclusive; a missing algorithm is not tested.
#include "analysis/claims.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"

namespace swarmbench {
namespace {

// Paper-like grid: n in {5, 10, 15} x m in {10, 20, 30} (problems 1..9), 10 runs; TPD
// per robot = base + n + 2 m (+ the algorithm's shift) + noise.
RunSet grid(double hbmo_shift, double noise = 4.0, std::uint64_t seed = 1) {
  RunSet s;
  s.experiment = "constructed";
  s.runs_per_cell = 10;
  s.variants = {"hbmo-tabu", "aco", "pso"};
  int problem = 1;
  for (const int n : {5, 10, 15}) {
    for (const int m : {10, 20, 30}) {
      s.conditions.push_back({"problem=" + std::to_string(problem), problem, n, m, 16.0, "all conditions", 150, 1.0});
      ++problem;
    }
  }
  Rng rng(seed);
  for (std::size_t c = 0; c < s.conditions.size(); ++c) {
    for (int run = 1; run <= 10; ++run) {
      const double world = 10.0 * rng.normal();  // a world's difficulty, shared by the algorithms
      for (std::size_t v = 0; v < 3; ++v) {
        RunRecord r;
        r.condition = c;
        r.variant = v;
        r.run = run;
        r.robots = s.conditions[c].robots;
        const double per_robot = 100.0 + r.robots + 2.0 * s.conditions[c].obstacles + world +
                                 (v == 0 ? hbmo_shift : 0.0) + noise * rng.normal();
        r.tpd = per_robot * r.robots;
        r.autd = per_robot;
        r.box_blocked = v == 0 ? 0 : 1;
        s.runs.push_back(r);
      }
    }
  }
  return s;
}

// Appends `other`'s conditions to `s` as group `group` (labels suffixed), with its runs;
// each rival's run (variant > 0) is also added as variant + `rival_copy_offset` when
// that is not 0 (aco-tabu and pso-tabu with the bare rivals' values).
void append_group(RunSet& s, const RunSet& other, const std::string& group, std::size_t rival_copy_offset) {
  const std::size_t offset = s.conditions.size();
  for (ConditionInfo c : other.conditions) {
    c.label += " " + group;
    c.group = group;
    s.conditions.push_back(c);
  }
  for (RunRecord r : other.runs) {
    r.condition += offset;
    s.runs.push_back(r);
    if (rival_copy_offset > 0 && r.variant > 0) {
      r.variant += rival_copy_offset;
      s.runs.push_back(r);
    }
  }
}

ClaimResult find(const std::vector<ClaimResult>& claims, const std::string& id) {
  for (const auto& c : claims) {
    if (c.id == id) return c;
  }
  throw std::runtime_error("no claim " + id);
}

TEST(Claims, ALowerSubjectIsSupportedAndAHigherOneContradicted) {
  const std::vector<ClaimResult> lower = judge_claims(grid(-5.0));
  EXPECT_EQ(find(lower, "C1").verdict, Verdict::supported);
  EXPECT_EQ(find(lower, "C2").verdict, Verdict::supported);
  EXPECT_LT(find(lower, "C1").p_value, 1e-4);  // an effect of 0.9 sd over 90 pairs: z near -7
  EXPECT_LT(find(lower, "C1").statistic, 0.0);
  const std::vector<ClaimResult> higher = judge_claims(grid(+5.0));
  EXPECT_EQ(find(higher, "C1").verdict, Verdict::contradicted);
  EXPECT_EQ(find(higher, "C2").verdict, Verdict::contradicted);
}

TEST(Claims, NoDifferenceIsInconclusiveAtTheNominalRate) {
  // Under the null the verdict is rarely anything else: at alpha = 0.05 with Holm over
  // two rivals, fewer than 5% of 60 seeds should be decided either way.
  int decided = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    decided += find(judge_claims(grid(0.0, 4.0, seed)), "C1").verdict != Verdict::inconclusive ? 1 : 0;
  }
  EXPECT_LE(decided, 8);
}

TEST(Claims, TrendsInNAndMAreFoundOnPerRobotValues) {
  const std::vector<ClaimResult> claims = judge_claims(grid(0.0));
  EXPECT_EQ(find(claims, "C3").verdict, Verdict::supported);  // per robot rises with n
  EXPECT_EQ(find(claims, "C4").verdict, Verdict::supported);  // and with m
  EXPECT_NE(find(claims, "C3").rows.find("blocks"), std::string::npos);
}

TEST(Claims, CollisionsContradictC8AndMissingAlgorithmsAreNotTested) {
  RunSet s = grid(0.0);
  EXPECT_EQ(find(judge_claims(s), "C8").verdict, Verdict::supported);  // hbmo-tabu never hit a box here
  s.runs.front().box_swept = 1;
  EXPECT_EQ(find(judge_claims(s), "C8").verdict, Verdict::contradicted);
  s.variants = {"hbmo-tabu", "greedy", "oracle"};
  const ClaimResult c1 = find(judge_claims(s), "C1");
  EXPECT_EQ(c1.verdict, Verdict::not_tested);
  EXPECT_NE(c1.test.find("needs"), std::string::npos);
  EXPECT_EQ(find(judge_claims(s), "C5").verdict, Verdict::not_tested);
}

TEST(Claims, GroupsAreJudgedApart) {
  RunSet s = grid(-3.0);
  // A second accounting: the same problems labelled apart, where hbmo-tabu is worse.
  append_group(s, grid(+3.0, 4.0, 2), "screen_cost=1", 0);
  const std::vector<ClaimResult> claims = judge_claims(s);
  ASSERT_EQ(claims.size(), 16U);
  EXPECT_EQ(claims[0].group, "all conditions");
  EXPECT_EQ(claims[0].verdict, Verdict::supported);
  EXPECT_EQ(claims[8].group, "screen_cost=1");
  EXPECT_EQ(claims[8].verdict, Verdict::contradicted);
}

// hbmo-tabu alone along one world axis (levels 1..4 of speed, robots or obstacles), 20
// runs sharing a world per run: t50 and the capture time are base + slope * level + noise.
RunSet along(const std::string& axis, double slope, std::uint64_t seed = 1) {
  RunSet s;
  s.experiment = "constructed-" + axis;
  s.runs_per_cell = 20;
  s.variants = {"hbmo-tabu"};
  for (int level = 1; level <= 4; ++level) {
    ConditionInfo c{axis + "=" + std::to_string(4 * level), 0, 5, 5, 16.0, "all conditions", 150, 1.0};
    if (axis == "speed") c.speed = 4 * level;
    if (axis == "robots") c.robots = 4 * level;
    if (axis == "obstacles") c.obstacles = 4 * level;
    s.conditions.push_back(c);
  }
  Rng rng(seed);
  for (int run = 1; run <= 20; ++run) {
    const double world = 5.0 * rng.normal();
    for (std::size_t c = 0; c < s.conditions.size(); ++c) {
      RunRecord r;
      r.condition = c;
      r.run = run;
      r.robots = s.conditions[c].robots;
      r.t50 = 40.0 + world + slope * static_cast<double>(c) + 2.0 * rng.normal();
      r.capture_time = r.t50 * 2.0;
      s.runs.push_back(r);
    }
  }
  return s;
}

TEST(Claims, FallOffTrendsAreJudgedOnHalfTimesAndCaptureTimes) {
  // C5: t50 falls as v rises (lower v, slower fall-off); rising t50 contradicts it.
  EXPECT_EQ(find(judge_claims(along("speed", -3.0)), "C5").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("speed", +3.0)), "C5").verdict, Verdict::contradicted);
  // C6: t50 rises with n; C7: the capture time rises with m.
  EXPECT_EQ(find(judge_claims(along("robots", 3.0)), "C6").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("obstacles", 3.0)), "C7").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("obstacles", -3.0)), "C7").verdict, Verdict::contradicted);
  // A flat axis is inconclusive at about the nominal rate; an axis not varied is not tested.
  int decided = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    decided += find(judge_claims(along("robots", 0.0, seed)), "C6").verdict != Verdict::inconclusive ? 1 : 0;
  }
  EXPECT_LE(decided, 6);
  EXPECT_EQ(find(judge_claims(along("robots", 3.0)), "C5").verdict, Verdict::not_tested);
}

TEST(Claims, EqualInformationIsJudgedAndAFreeScreenWinIsSaidToHoldOnlyThere) {
  // Two accountings of the same grid with the screened rivals: with the free screen
  // hbmo-tabu is lower than every rival; at equal accounting it is not.
  RunSet s = grid(-5.0);
  s.variants = {"hbmo-tabu", "aco", "pso", "aco-tabu", "pso-tabu"};
  const std::size_t base = s.runs.size();
  for (std::size_t i = 0; i < base; ++i) {
    if (s.runs[i].variant == 0) continue;
    RunRecord r = s.runs[i];
    r.variant += 2;  // aco-tabu, pso-tabu: the rivals' values again
    s.runs.push_back(r);
  }
  for (ConditionInfo& c : s.conditions) {
    c.label += " screen_cost=0";
    c.group = "screen_cost=0";
    c.screen_cost = 0.0;
  }
  append_group(s, grid(0.0, 4.0, 3), "screen_cost=1", 2);
  const std::vector<ClaimResult> claims = judge_claims(s);
  int equal_information = 0;
  for (const ClaimResult& c : claims) {
    if (c.id != "C1") continue;
    equal_information += c.claim.find("equal information") != std::string::npos ? 1 : 0;
    if (c.group == "screen_cost=0") {
      EXPECT_EQ(c.verdict, Verdict::supported) << c.claim;
      EXPECT_NE(c.note.find("only with the free screen"), std::string::npos) << c.claim;
    } else {
      EXPECT_NE(c.verdict, Verdict::supported) << c.claim;
      EXPECT_NE(c.note.find("only with the free screen"), std::string::npos) << c.claim;
    }
  }
  EXPECT_EQ(equal_information, 2);  // one per accounting
}

TEST(Claims, PairwiseComparisonsAreHolmAdjustedAndSigned) {
  const std::vector<PairComparison> pairs = compare_all_pairs(grid(-3.0), Metric::atpd);
  ASSERT_EQ(pairs.size(), 3U);  // hbmo-aco, hbmo-pso, aco-pso
  EXPECT_LT(pairs[0].test.z, 0.0);
  EXPECT_GT(pairs[0].a_lower, 0.5);
  for (const auto& p : pairs) EXPECT_GE(p.p_holm, p.test.p_value);
  const RankTest ranks = rank_variants(grid(-3.0), Metric::atpd);
  EXPECT_EQ(ranks.blocks, 90U);
  EXPECT_LT(ranks.friedman.mean_ranks[0], ranks.friedman.mean_ranks[1]);
  EXPECT_GT(ranks.critical_difference, 0.0);
}

}  // namespace
}  // namespace swarmbench
