#pragma once
// The report's verdict tables (protocol §7), each a TextTable: the leaderboard that opens
// an experiment's page, the claims, every pairwise comparison and the ranks; each made
// from the experiment's tests, computed once (judge_experiment).
#include <string>
#include <vector>

#include "analysis/claims.hpp"
#include "analysis/ranks.hpp"
#include "analysis/run_records.hpp"
#include "analysis/text_table.hpp"
#include "analysis/verdict_settings.hpp"

namespace swarmbench {

// Every test of one experiment, shared by its tables and figures.
struct ExperimentTests {
  std::vector<ClaimResult> claims;    // judge_claims
  std::vector<PairComparison> pairs;  // compare_all_pairs
  std::vector<RankTest> ranks;        // rank_treatments of ATPD, then of AUTD
};
ExperimentTests judge_experiment(const RunSet& s, const VerdictSettings& v);

struct Leaderboard {
  std::vector<TextTable> tables;   // per metric: the ranks, then each pair's verdict
  std::vector<std::string> notes;  // sentences: the family, the unit, where ranks and paired tests disagree
};
// Per metric with a rank test of 2 or more treatments: its ranks, then its pairs' verdicts.
Leaderboard leaderboard(const RunSet& s, const ExperimentTests& tests, const VerdictSettings& v);

// Every claim row with its test, effect, p-values and minimal detectable effect.
TextTable claims_table(const RunSet& s, const std::vector<ClaimResult>& claims, const VerdictSettings& v);
// Every pairwise comparison, Holm over all of them.
TextTable comparisons_table(const RunSet& s, const std::vector<PairComparison>& pairs, const VerdictSettings& v);
// Every treatment's Friedman mean rank, per metric.
TextTable ranks_table(const RunSet& s, const std::vector<RankTest>& ranks);

}  // namespace swarmbench
