#pragma once
// Comparisons between the algorithms of one results database, and the paper's claims
// (protocol §7) judged on it with the tests of analysis/statistics.hpp.
//
// Pairs are blocks (condition, run): every algorithm of an experiment runs on the same
// worlds, so values are compared within a block. A claim's verdict at alpha:
// "supported" when its test rejects the null in the claimed direction, "contradicted"
// when it rejects it in the other, "inconclusive" otherwise, and "not tested" when the
// database lacks what the claim needs (saying what).
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/run_records.hpp"
#include "analysis/statistics.hpp"

namespace swarmbench {

enum class Metric { atpd, autd, atpd_per_robot };
const char* metric_name(Metric m);  // "ATPD", "AUTD", "ATPD per robot"
double metric_value(const RunRecord& r, Metric m);

struct PairComparison {
  Metric metric = Metric::atpd;
  std::size_t a = 0;  // variant indices
  std::size_t b = 0;
  stats::SignedRank test;  // of a - b over the blocks both have
  double p_holm = 1.0;     // within the metric's family of all pairs
  double a_lower = 0.5;    // Vargha-Delaney: P(a's value < b's) + P(equal) / 2
};

// Every pair of variants on `metric`, Holm-adjusted as one family.
std::vector<PairComparison> compare_all_pairs(const RunSet& runs, Metric metric);

struct RankTest {
  Metric metric = Metric::atpd;
  std::size_t blocks = 0;
  stats::Friedman friedman;
  double critical_difference = 0.0;  // Nemenyi, at alpha = 0.05
};
// Friedman over the blocks where every variant has a run (rank 1 = lowest value).
RankTest rank_variants(const RunSet& runs, Metric metric);

enum class Verdict { supported, contradicted, inconclusive, not_tested };
const char* verdict_name(Verdict v);

struct ClaimResult {
  std::string id;     // "C1"
  std::string group;  // the conditions judged (a group: conditions that differ only in the problem)
  std::string claim;  // in words
  Verdict verdict = Verdict::not_tested;
  std::string test;   // what was computed, or why nothing was
  double statistic = 0.0;
  double p_value = 1.0;
  std::string effect;  // name = value
  std::string rows;    // which runs it used
  std::string note;    // e.g. that it holds only with the free screen
};

// Every claim, judged in each group of conditions on its own (the fairness spec's two
// screen accountings are two groups; Table 1 is one; a figure spec's varied axis stays
// inside its group). C1 and C2 are judged twice where aco-tabu and pso-tabu ran: against
// the bare rivals and against the rivals with the screen (equal information). Trend
// claims (C3-C7) use normalised measures: per-robot TPD, the UTD half-time t50, the
// team's capture time censored at H. A claim supported only where the screen is free
// (screen_cost = 0) and not at equal accounting (screen_cost = 1) says so in `note`.
std::vector<ClaimResult> judge_claims(const RunSet& runs, double alpha = 0.05);

}  // namespace swarmbench
