// The report's verdict tables (analysis/verdict_tables.hpp): the leaderboard opens with
// the ranks, every pair's verdict has its interval, and the tables say their unit.
#include "analysis/verdict_tables.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/random.hpp"

namespace swarmbench {
namespace {

// hbmo-tabu, aco and pso on 40 worlds of one condition; hbmo-tabu lower by `shift` (of
// about 100), aco and pso alike.
RunSet three(double shift) {
  RunSet s;
  s.experiment = "constructed";
  s.variants = {"hbmo-tabu", "aco", "pso"};
  s.conditions.push_back({"problem=1", 1, 5, 10, 16.0, "all conditions", 150, 1.0});
  Rng rng(5);
  for (int run = 1; run <= 40; ++run) {
    const double world = 100.0 + 10.0 * rng.normal();
    for (std::size_t v = 0; v < 3; ++v) {
      RunRecord r;
      r.variant = v;
      r.run = run;
      r.world_seed = static_cast<std::uint64_t>(run);
      r.robots = 5;
      r.tpd = world + (v == 0 ? -shift : 0.0) + 2.0 * rng.normal();
      r.autd = r.tpd;
      s.runs.push_back(r);
    }
  }
  return s;
}

Leaderboard leaderboard_of(const RunSet& s) { return leaderboard(s, judge_experiment(s, {}), {}); }

std::size_t column(const TextTable& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) throw std::runtime_error("no column " + name);
  return static_cast<std::size_t>(it - t.header.begin());
}

TEST(VerdictTables, TheLeaderboardRanksFirstAndGivesEveryPairsVerdict) {
  const Leaderboard b = leaderboard_of(three(10.0));
  ASSERT_EQ(b.tables.size(), 4U);  // ATPD ranks, ATPD pairs, AUTD ranks, AUTD pairs
  const TextTable& ranks = b.tables[0];
  EXPECT_EQ(ranks.rows[0][column(ranks, "algorithm")], "hbmo-tabu");
  EXPECT_EQ(ranks.rows[0][column(ranks, "place")], "1");
  const TextTable& pairs = b.tables[1];
  ASSERT_EQ(pairs.rows.size(), 3U);
  EXPECT_EQ(pairs.rows[0][column(pairs, "winner")], "hbmo-tabu");
  EXPECT_NE(pairs.rows[0][column(pairs, "median ratio [95% CI]")].find('['), std::string::npos);
  EXPECT_EQ(pairs.rows[2][column(pairs, "winner")], "-");  // aco and pso
  const bool says_unit = std::any_of(b.notes.begin(), b.notes.end(), [](const std::string& n) {
    return n.find("unit of analysis is the world") != std::string::npos;
  });
  EXPECT_TRUE(says_unit);
}

TEST(VerdictTables, ASmallConsistentDifferenceIsExplainedWhereRanksAndPairsDisagree) {
  // hbmo-tabu lower in nearly every world by 1 in 100: the ranks separate it beyond the
  // CD, the paired verdict cannot call a difference inside the margin a win.
  const Leaderboard b = leaderboard_of(three(1.0));
  const bool explained = std::any_of(b.notes.begin(), b.notes.end(), [](const std::string& n) {
    return n.find("beyond the CD") != std::string::npos && n.find("margin") != std::string::npos;
  });
  EXPECT_TRUE(explained);
}

TEST(VerdictTables, InconclusiveClaimRowsPrintTheirMinimalDetectableEffect) {
  RunSet s = three(0.0);
  s.runs.resize(15);  // 5 worlds: nothing can be shown
  const TextTable t = claims_table(s, judge_claims(s), {});
  const std::size_t verdict = column(t, "verdict");
  const std::size_t mde = column(t, "minimal detectable effect (80% power)");
  std::size_t inconclusive = 0;
  for (const auto& row : t.rows) {
    if (row[verdict] != "inconclusive") continue;
    ++inconclusive;
    EXPECT_NE(row[mde].find("median ratio 0."), std::string::npos) << row[mde];
    EXPECT_NE(row[column(t, "unit")].find("5 worlds"), std::string::npos);
  }
  EXPECT_GE(inconclusive, 2U);
}

}  // namespace
}  // namespace swarmbench
