#include "analysis/verdict_tables.hpp"

#include <cmath>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "core/error.hpp"

namespace swarmbench {

void validate(const VerdictSettings& v) {
  auto open_unit = [](double x, const char* name) {
    if (!(x > 0.0 && x < 1.0)) throw Error(fmt::format("{} = {} is out of range: must be in (0, 1)", name, x));
  };
  open_unit(v.alpha, "alpha");
  open_unit(v.margin, "margin");
  open_unit(v.rho_margin, "rho margin");
}

TextTable comparisons_table(const RunSet& s, const VerdictSettings& /*v*/) {
  TextTable t;
  t.caption = fmt::format("{}: every pair of algorithms, paired Wilcoxon signed-rank over (condition, run) pairs, "
                          "Holm-adjusted per metric; A = P(first lower) + P(tie)/2",
                          s.experiment);
  t.header = {"metric", "first", "second", "pairs", "z", "p", "p (Holm)", "A (first lower)"};
  for (const Metric m : {Metric::atpd, Metric::autd}) {
    for (const PairComparison& c : compare_all_pairs(s, m)) {
      t.rows.push_back({metric_name(m), s.variants[c.a], s.variants[c.b], std::to_string(c.test.n), cell_fixed(c.test.z),
                        cell_sci(c.test.p_value), cell_sci(c.p_holm), cell_fixed(c.a_lower, 3)});
    }
  }
  return t;
}

TextTable ranks_table(const RunSet& s, const VerdictSettings& /*v*/) {
  TextTable t;
  t.header = {"metric", "blocks", "Friedman chi2", "p", "Nemenyi CD"};
  for (const auto& v : s.variants) t.header.push_back("mean rank " + v);
  for (const Metric m : {Metric::atpd, Metric::autd}) {
    const RankTest r = rank_variants(s, m);
    if (r.friedman.mean_ranks.empty()) continue;
    std::vector<std::string> row{metric_name(m), std::to_string(r.blocks), cell_fixed(r.friedman.statistic),
                                 cell_sci(r.friedman.p_value), cell_fixed(r.critical_difference, 3)};
    for (const double mr : r.friedman.mean_ranks) row.push_back(cell_fixed(mr, 3));
    t.rows.push_back(std::move(row));
  }
  t.caption = fmt::format("{}: Friedman over the (condition, run) blocks where every algorithm ran; rank 1 = lowest; "
                          "two algorithms differ at alpha = 0.05 when their mean ranks differ by more than the CD",
                          s.experiment);
  return t;
}

TextTable claims_table(const RunSet& s, const VerdictSettings& /*v*/) {
  TextTable t;
  t.caption = fmt::format("{}: the paper's claims (protocol section 7), alpha = 0.05", s.experiment);
  t.header = {"claim", "", "conditions", "verdict", "test", "statistic", "p", "effect size", "rows", "note"};
  for (const ClaimResult& c : judge_claims(s)) {
    const bool tested = c.verdict != Verdict::not_tested;
    t.rows.push_back({c.id, c.claim, c.group, verdict_name(c.verdict), c.test, tested ? cell_sci(c.statistic) : "-",
                      tested ? cell_sci(c.p_value) : "-", c.effect.empty() ? "-" : c.effect, c.rows.empty() ? "-" : c.rows,
                      c.note.empty() ? "-" : c.note});
  }
  return t;
}

Leaderboard leaderboard(const RunSet& s, const VerdictSettings& v) {
  return {{ranks_table(s, v), comparisons_table(s, v)}, {}};
}

}  // namespace swarmbench
