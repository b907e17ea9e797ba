// The leaderboard's ranks (analysis/ranks.hpp): every distinct run counted once, over
// independent worlds.
#include "analysis/ranks.hpp"

#include <gtest/gtest.h>

#include "core/random.hpp"

namespace swarmbench {
namespace {

// Two screen costs over 30 worlds (problem p, run 1, world seed p): "plain" ignores the
// screen (the same runs at both costs), "screened" does not.
RunSet two_accountings(bool plain_identical) {
  RunSet s;
  s.experiment = "constructed";
  s.variants = {"plain", "screened"};
  for (const double cost : {0.0, 1.0}) {
    for (int p = 1; p <= 30; ++p) {
      const std::string g = cost == 0.0 ? "screen_cost=0" : "screen_cost=1";
      s.conditions.push_back({"problem=" + std::to_string(p) + " " + g, p, 5, 10, 16.0, g, 150, cost});
    }
  }
  Rng rng(3);
  std::vector<double> plain(31);
  for (double& x : plain) x = 100.0 + 10.0 * rng.normal();
  for (std::size_t c = 0; c < s.conditions.size(); ++c) {
    const int p = s.conditions[c].problem;
    const bool charged = s.conditions[c].screen_cost == 1.0;
    for (std::size_t v = 0; v < 2; ++v) {
      RunRecord r;
      r.condition = c;
      r.variant = v;
      r.run = 1;
      r.world_seed = static_cast<std::uint64_t>(p);
      r.robots = 5;
      r.tpd = v == 0 ? plain[p] + (charged && !plain_identical ? 0.5 : 0.0) : plain[p] + (charged ? 20.0 : -20.0);
      r.autd = r.tpd;
      s.runs.push_back(r);
    }
  }
  return s;
}

TEST(Ranks, AnIdenticalRunIsCountedOnce) {
  const RankTest r = rank_treatments(two_accountings(true), Metric::atpd);
  ASSERT_EQ(r.treatments.size(), 3U);  // plain once; screened at each cost
  EXPECT_EQ(r.treatments[0], "plain");
  EXPECT_EQ(r.treatments[1], "screened [screen_cost=0]");
  EXPECT_EQ(r.treatments[2], "screened [screen_cost=1]");
  EXPECT_EQ(r.merged, 1U);
  EXPECT_EQ(r.blocks, 30U);  // worlds, not (condition, run) blocks
  EXPECT_DOUBLE_EQ(r.friedman.mean_ranks[1], 1.0);  // screened at the free screen: lowest everywhere
  EXPECT_DOUBLE_EQ(r.friedman.mean_ranks[2], 3.0);
  EXPECT_GT(r.critical_difference, 0.0);
}

TEST(Ranks, RunsThatDifferAreNotMerged) {
  const RankTest r = rank_treatments(two_accountings(false), Metric::atpd);
  EXPECT_EQ(r.treatments.size(), 4U);
  EXPECT_EQ(r.merged, 0U);
  EXPECT_EQ(r.treatments[0], "plain [screen_cost=0]");
}

TEST(Ranks, ConditionsThatShareAWorldAreOneUnit) {
  RunSet s = two_accountings(true);
  for (RunRecord& r : s.runs) r.world_seed = r.world_seed % 5;  // 30 problems, 5 worlds
  EXPECT_EQ(rank_treatments(s, Metric::atpd).blocks, 5U);
}

}  // namespace
}  // namespace swarmbench
