// The claims' verdicts on constructed run sets, where the truth is known: a clear
// difference is supported in its direction and contradicted in the other; no difference
// is negligible or inconclusive, and a real difference inside the margin is never
// supported; dependent pairs are one unit; a missing algorithm is not tested.
#include "analysis/claims.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/random.hpp"

namespace swarmbench {
namespace {

// Paper-like grid: n in {5, 10, 15} x m in {10, 20, 30} (problems 1..9), 10 runs; TPD
// per robot = base + n + 2 m (+ the algorithm's shift) + noise.
// Each (condition, run) is its own world unless `shared_worlds`, where run r of every
// condition is world r (the figure specs' layout).
RunSet grid(double hbmo_shift, double noise = 4.0, std::uint64_t seed = 1, bool shared_worlds = false) {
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
        r.world_seed = shared_worlds ? static_cast<std::uint64_t>(run) : 1000 * seed + 100 * c + run;
        r.robots = s.conditions[c].robots;
        const double per_robot = 100.0 + 3.0 * r.robots + 2.0 * s.conditions[c].obstacles + world +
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
  const std::vector<ClaimResult> lower = judge_claims(grid(-10.0));
  EXPECT_EQ(find(lower, "C1").claim_verdict, Verdict::supported);
  EXPECT_EQ(find(lower, "C2").claim_verdict, Verdict::supported);
  const ClaimResult c1 = find(lower, "C1");
  const PairedEffect& e = *c1.paired;
  EXPECT_LT(e.p, 1e-4);  // a shift of 2.5 noise sd over 90 worlds
  EXPECT_LT(e.z, 0.0);
  EXPECT_LT(e.ratio.hi, 1.0 / 1.02);  // 10 of about 150 per robot: a ratio near 0.93
  EXPECT_GT(e.lower.lo, 0.8);
  EXPECT_EQ(e.units, 90U);
  const std::vector<ClaimResult> higher = judge_claims(grid(+10.0));
  EXPECT_EQ(find(higher, "C1").claim_verdict, Verdict::contradicted);
  EXPECT_EQ(find(higher, "C2").claim_verdict, Verdict::contradicted);
}

TEST(Claims, BothRivalsHaveARowAndTheClaimNeedsBoth) {
  RunSet s = grid(-10.0);
  for (RunRecord& r : s.runs) {
    if (r.variant == 2) r.tpd *= 0.9;  // pso as good as hbmo-tabu on TPD
  }
  const std::vector<ClaimResult> claims = judge_claims(s);
  std::map<std::string, Verdict> c1;
  for (const ClaimResult& c : claims) {
    if (c.id == "C1") c1[c.rival] = c.verdict;
  }
  ASSERT_EQ(c1.size(), 2U);
  EXPECT_EQ(c1["aco"], Verdict::supported);
  EXPECT_NE(c1["pso"], Verdict::supported);
  EXPECT_NE(find(claims, "C1").claim_verdict, Verdict::supported);
}

TEST(Claims, NoDifferenceIsRarelyDecidedAndUsuallyNegligible) {
  // Under the null: at alpha = 0.05 with Holm over the family, fewer than 5% of 60 seeds
  // are decided either way; with 90 worlds and a noise of 4 in 150, the interval is
  // narrow enough that TOST finds the difference negligible in most.
  int decided = 0;
  int negligible = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Verdict v = find(judge_claims(grid(0.0, 4.0, seed)), "C1").verdict;
    decided += v == Verdict::supported || v == Verdict::contradicted ? 1 : 0;
    negligible += v == Verdict::negligible ? 1 : 0;
  }
  EXPECT_LE(decided, 3);
  EXPECT_GE(negligible, 45);
}

TEST(Claims, ARealDifferenceInsideTheMarginIsNeverSupported) {
  // hbmo-tabu lower by 0.5% with little noise: significant, but within the 2% margin.
  int supported = 0;
  int significant = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ClaimResult c = find(judge_claims(grid(-0.75, 0.5, seed)), "C1");
    supported += c.verdict == Verdict::supported ? 1 : 0;
    significant += c.paired->p_holm < 0.05 ? 1 : 0;
  }
  EXPECT_EQ(supported, 0);
  EXPECT_GE(significant, 18);
  // A margin below the effect supports it.
  VerdictSettings narrow;
  narrow.margin = 0.001;
  EXPECT_EQ(find(judge_claims(grid(-0.75, 0.5, 1), narrow), "C1").verdict, Verdict::supported);
}

TEST(Claims, PairsThatShareAWorldAreOneUnit) {
  const ClaimResult independent = find(judge_claims(grid(-10.0)), "C1");
  const ClaimResult shared = find(judge_claims(grid(-10.0, 4.0, 1, true)), "C1");
  EXPECT_EQ(independent.paired->units, 90U);
  EXPECT_EQ(shared.paired->units, 10U);  // 9 conditions x 10 runs, 10 worlds
  EXPECT_EQ(shared.paired->pairs, 90U);
  // hbmo-tabu is lower in every world either way; 10 units can give no p below
  // 2 Phi(-27.5 / sqrt(96.25)) = 0.00506, 90 give far less.
  EXPECT_LT(independent.paired->p, 1e-10);
  EXPECT_NEAR(shared.paired->p, 0.00506, 5e-5);
  EXPECT_NE(shared.unit.find("10 worlds"), std::string::npos);
}

// Over ten constructed data sets (per robot, +3 per robot and +2 per box, a world's
// difficulty of sd 10 and noise of sd 4), the trends are found in every one: at +1 per
// robot, C3 was found in 12 of 20, so one seed's verdict said little.
TEST(Claims, TrendsAreFoundWhateverTheSeed) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::vector<ClaimResult> claims = judge_claims(grid(0.0, 4.0, seed));
    EXPECT_EQ(find(claims, "C3").verdict, Verdict::supported) << seed;
    EXPECT_EQ(find(claims, "C4").verdict, Verdict::supported) << seed;
  }
}

TEST(Claims, TrendsInNAndMAreFoundOnPerRobotValues) {
  const std::vector<ClaimResult> claims = judge_claims(grid(0.0));
  EXPECT_EQ(find(claims, "C3").verdict, Verdict::supported);  // per robot rises with n
  EXPECT_EQ(find(claims, "C4").verdict, Verdict::supported);  // and with m
  EXPECT_GT(find(claims, "C4").trend->rho.lo, 0.1);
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
  RunSet s = grid(-10.0);
  // A second accounting: the same problems labelled apart, where hbmo-tabu is worse.
  append_group(s, grid(+10.0, 4.0, 2), "screen_cost=1", 0);
  const std::vector<ClaimResult> claims = judge_claims(s);
  ASSERT_EQ(claims.size(), 20U);  // per group: C1 and C2 against two rivals each, C3-C8
  EXPECT_EQ(claims[0].group, "all conditions");
  EXPECT_EQ(claims[0].claim_verdict, Verdict::supported);
  EXPECT_EQ(claims[10].group, "screen_cost=1");
  EXPECT_EQ(claims[10].claim_verdict, Verdict::contradicted);
}

TEST(Claims, HolmRunsOverEveryClaimRowOfTheRunSet) {
  const RunSet one = grid(-3.0);
  RunSet two = grid(-3.0);
  append_group(two, grid(+3.0, 4.0, 2), "screen_cost=1", 0);
  const ClaimResult alone = find(judge_claims(one), "C1");
  const ClaimResult in_family = find(judge_claims(two), "C1");
  EXPECT_EQ(alone.paired->p, in_family.paired->p);
  EXPECT_GT(in_family.paired->p_holm, alone.paired->p_holm);  // a larger family
  for (const ClaimResult& c : judge_claims(two)) {
    if (c.paired) {
      EXPECT_GE(c.paired->p_holm, c.paired->p);
    }
    if (c.trend) {
      EXPECT_GE(c.trend->p_holm, c.trend->p);
    }
  }
}

// hbmo-tabu alone along one world axis (levels 1..4 of speed, robots or obstacles), 20
// runs sharing a world per run: t50 and the capture time are base + slope * level + noise;
// along the speed, t50 v is (so t50 is that over v: slower by kinematics alone).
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
      r.world_seed = 100 * seed + static_cast<std::uint64_t>(run);
      r.robots = s.conditions[c].robots;
      const double value = 40.0 + world + slope * static_cast<double>(c) + 2.0 * rng.normal();
      r.t50 = axis == "speed" ? 16.0 * value / s.conditions[c].speed : value;
      r.capture_time = r.t50 * 2.0;
      s.runs.push_back(r);
    }
  }
  return s;
}

TEST(Claims, FallOffTrendsAreJudgedOnHalfTimesAndCaptureTimes) {
  // C5 on t50 v: falling along v supports it, rising contradicts it; a t50 that falls
  // only as 1 / v (the kinematics) is no evidence either way.
  EXPECT_EQ(find(judge_claims(along("speed", -3.0)), "C5").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("speed", +3.0)), "C5").verdict, Verdict::contradicted);
  int kinematic_decided = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Verdict v = find(judge_claims(along("speed", 0.0, seed)), "C5").verdict;
    kinematic_decided += v == Verdict::supported || v == Verdict::contradicted ? 1 : 0;
  }
  EXPECT_LE(kinematic_decided, 4);
  // C6: t50 rises with n; C7: the capture time rises with m.
  EXPECT_EQ(find(judge_claims(along("robots", 3.0)), "C6").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("obstacles", 3.0)), "C7").verdict, Verdict::supported);
  EXPECT_EQ(find(judge_claims(along("obstacles", -3.0)), "C7").verdict, Verdict::contradicted);
  // A flat axis is decided at about the nominal rate; an axis not varied is not tested.
  int decided = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Verdict v = find(judge_claims(along("robots", 0.0, seed)), "C6").verdict;
    decided += v == Verdict::supported || v == Verdict::contradicted ? 1 : 0;
  }
  EXPECT_LE(decided, 4);
  EXPECT_EQ(find(judge_claims(along("robots", 3.0)), "C5").verdict, Verdict::not_tested);
}

TEST(Claims, EqualInformationIsJudgedAndAFreeScreenWinIsSaidToHoldOnlyThere) {
  // Two accountings of the same grid with the screened rivals: with the free screen
  // hbmo-tabu is lower than every rival; at equal accounting it is not.
  RunSet s = grid(-10.0);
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
      EXPECT_EQ(c.claim_verdict, Verdict::supported) << c.claim;
      EXPECT_NE(c.note.find("only with the free screen"), std::string::npos) << c.claim;
    } else {
      EXPECT_NE(c.claim_verdict, Verdict::supported) << c.claim;
      EXPECT_NE(c.note.find("only with the free screen"), std::string::npos) << c.claim;
    }
  }
  EXPECT_EQ(equal_information, 4);  // one per rival and accounting
}

TEST(Claims, PairwiseComparisonsAreHolmAdjustedAndSignedWithinGroups) {
  const std::vector<PairComparison> pairs = compare_all_pairs(grid(-10.0));
  ASSERT_EQ(pairs.size(), 6U);  // hbmo-aco, hbmo-pso, aco-pso on ATPD and AUTD
  EXPECT_EQ(pairs[0].verdict, Verdict::supported);  // hbmo-tabu, the first, lower
  EXPECT_LT(pairs[0].effect.z, 0.0);
  EXPECT_GT(pairs[0].effect.lower.estimate, 0.5);
  EXPECT_EQ(pairs[2].verdict, Verdict::negligible);  // aco and pso: the same distribution
  for (const auto& p : pairs) EXPECT_GE(p.effect.p_holm, p.effect.p);
  RunSet two = grid(-10.0);
  append_group(two, grid(-10.0, 4.0, 2), "screen_cost=1", 0);
  const std::vector<PairComparison> grouped = compare_all_pairs(two);
  ASSERT_EQ(grouped.size(), 12U);
  for (const auto& p : grouped) EXPECT_EQ(p.effect.units, 90U);  // never pooled across groups
}

}  // namespace
}  // namespace swarmbench
