#pragma once
// Comparisons between the algorithms of one results database, and the paper's claims
// (protocol §7) judged on it by the method of analysis/verdicts.hpp.
//
// Pairs are the runs of two algorithms in one (condition, run), compared within a group
// of conditions; pairs or blocks whose runs share a world seed are one unit of analysis.
// Verdicts: supported, contradicted, negligible, inconclusive (with the minimal
// detectable effect), or not tested when the database lacks what a claim needs (saying
// what). Holm's families: every claim row of the run set; every pairwise comparison.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/run_records.hpp"
#include "analysis/verdicts.hpp"

namespace swarmbench {

enum class Metric { atpd, autd, atpd_per_robot };
const char* metric_name(Metric m);  // "ATPD", "AUTD", "ATPD per robot"
double metric_value(const RunRecord& r, Metric m);

struct PairComparison {
  Metric metric = Metric::atpd;
  std::string group;
  std::size_t a = 0;  // variant indices, a < b
  std::size_t b = 0;
  PairedEffect effect;  // of a against b
  Verdict verdict = Verdict::inconclusive;  // supported: a lower; contradicted: b lower
};
const char* comparison_verdict_name(Verdict v);  // "first lower", "second lower", ...

// Every pair of variants within each group, on ATPD and AUTD, Holm over all of them.
std::vector<PairComparison> compare_all_pairs(const RunSet& runs, const VerdictSettings& v = {});

struct ClaimResult {
  std::string id;      // "C1"
  std::string group;   // the conditions judged (a group: conditions that differ only in their world axes)
  std::string claim;   // in words
  std::string rival;   // C1, C2: this row's rival; empty for the others
  Verdict verdict = Verdict::not_tested;        // this row's
  Verdict claim_verdict = Verdict::not_tested;  // the claim's over its rows (C1, C2: every rival)
  std::string test;    // what was computed, or why nothing was
  std::string unit;    // the unit of analysis, in words
  std::optional<PairedEffect> paired;  // C1, C2
  std::optional<TrendEffect> trend;    // C3-C7
  std::string effect;  // in words
  std::string rows;    // which runs it used
  std::string note;    // e.g. that it holds only with the free screen
};

// Every claim, judged in each group of conditions on its own (the fairness spec's two
// screen accountings are two groups; Table 1 is one; a figure spec's varied axis stays
// inside its group). C1 and C2 have a row per rival: aco and pso, and aco-tabu and
// pso-tabu where they ran (equal information). Trend claims (C3-C7) use per-robot TPD,
// t50 v, t50 and the team's capture time. A claim supported only where the screen is
// free (screen_cost = 0) and not at equal accounting (screen_cost = 1) says so in `note`.
std::vector<ClaimResult> judge_claims(const RunSet& runs, const VerdictSettings& v = {});

}  // namespace swarmbench
