#include "analysis/verdict_tables.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/ranks.hpp"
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

namespace {

std::string interval(const stats::Interval& i) {
  return fmt::format("{} [{}, {}]", cell_fixed(i.estimate, 3), cell_fixed(i.lo, 3), cell_fixed(i.hi, 3));
}

std::string family_note(const RunSet& s, const char* what, const VerdictSettings& v) {
  return fmt::format("{}: Holm over every {} of {} (raw and adjusted p shown); alpha = {} two-sided, {} per direction; "
                     "margin: median ratio within [1/{}, {}] (rho within +-{} for trends) is negligible (TOST at {})",
                     s.experiment, what, s.experiment, v.alpha, v.alpha / 2.0, 1.0 + v.margin, 1.0 + v.margin,
                     v.rho_margin, v.alpha / 2.0);
}

std::string winner(const RunSet& s, const PairComparison& c) {
  if (c.verdict == Verdict::supported) return s.variants[c.a];
  if (c.verdict == Verdict::contradicted) return s.variants[c.b];
  return "-";
}

// The treatment that stands for variant v's runs in `group`.
std::size_t treatment_of(const RankTest& r, std::size_t v, const std::string& group) {
  for (std::size_t t = 0; t < r.treatments.size(); ++t) {
    if (r.variant[t] == v && std::find(r.groups[t].begin(), r.groups[t].end(), group) != r.groups[t].end()) return t;
  }
  return r.treatments.size();
}

}  // namespace

ExperimentTests judge_experiment(const RunSet& s, const VerdictSettings& v) {
  return {judge_claims(s, v), compare_all_pairs(s, v), {rank_treatments(s, Metric::atpd), rank_treatments(s, Metric::autd)}};
}

TextTable claims_table(const RunSet& s, const std::vector<ClaimResult>& claims, const VerdictSettings& v) {
  TextTable t;
  t.caption = family_note(s, "claim row", v) + "; the unit of analysis is the world (runs sharing a world seed)";
  t.header = {"claim", "", "conditions", "against", "verdict", "claim verdict", "effect [95% CI]", "P(hbmo-tabu lower) [95% CI]",
              "z", "p", "p (Holm)", "TOST p (Holm)", "minimal detectable effect (80% power)", "unit", "test", "note"};
  for (const ClaimResult& c : claims) {
    std::vector<std::string> row{c.id, c.claim, c.group, c.rival.empty() ? "-" : c.rival, verdict_name(c.verdict),
                                 verdict_name(c.claim_verdict)};
    if (c.paired) {
      const PairedEffect& e = *c.paired;
      row.insert(row.end(), {"median ratio " + interval(e.ratio), interval(e.lower), cell_fixed(e.z), cell_sci(e.p),
                             cell_sci(e.p_holm), cell_sci(e.tost_holm),
                             fmt::format("median ratio {} or {}; P(lower) {}", cell_fixed(e.mde_ratio, 3),
                                         cell_fixed(1.0 / e.mde_ratio, 3), cell_fixed(e.mde_lower, 3))});
    } else if (c.trend) {
      const TrendEffect& e = *c.trend;
      row.insert(row.end(), {"rho " + interval(e.rho), "-", cell_fixed(e.z), cell_sci(e.p), cell_sci(e.p_holm),
                             cell_sci(e.tost_holm), fmt::format("rho {}", cell_fixed(e.mde_rho, 3))});
    } else {
      row.insert(row.end(), {c.effect.empty() ? "-" : c.effect, "-", "-", "-", "-", "-", "-"});
    }
    row.insert(row.end(), {c.unit.empty() ? "-" : c.unit, c.test, c.note.empty() ? "-" : c.note});
    t.rows.push_back(std::move(row));
  }
  return t;
}

TextTable comparisons_table(const RunSet& s, const std::vector<PairComparison>& pairs, const VerdictSettings& v) {
  TextTable t;
  t.caption = family_note(s, "pairwise comparison", v) +
              "; pairs within a group, the unit of analysis is the world (runs sharing a world seed); "
              "ratio: first / second, below 1 when the first is lower";
  t.header = {"metric", "conditions", "first", "second", "verdict", "winner", "worlds", "pairs", "median ratio [95% CI]",
              "P(first lower) [95% CI]", "z", "p", "p (Holm)", "TOST p (Holm)", "minimal detectable ratio (80% power)"};
  for (const PairComparison& c : pairs) {
    const PairedEffect& e = c.effect;
    t.rows.push_back({metric_name(c.metric), c.group, s.variants[c.a], s.variants[c.b], comparison_verdict_name(c.verdict),
                      winner(s, c), std::to_string(e.units), std::to_string(e.pairs), interval(e.ratio), interval(e.lower),
                      cell_fixed(e.z), cell_sci(e.p), cell_sci(e.p_holm), cell_sci(e.tost_holm),
                      fmt::format("{} or {}", cell_fixed(e.mde_ratio, 3), cell_fixed(1.0 / e.mde_ratio, 3))});
  }
  return t;
}

TextTable ranks_table(const RunSet& s, const std::vector<RankTest>& ranks) {
  TextTable t;
  t.caption = fmt::format("{}: Friedman over the worlds (units) where every distinct algorithm run ran, on each world's "
                          "mean ln(x + 1); rank 1 = lowest; two differ at alpha = 0.05 when their mean ranks differ by "
                          "more than the CD; runs identical at both screen costs are one treatment",
                          s.experiment);
  t.header = {"metric", "algorithm", "mean rank", "worlds", "Friedman chi2", "p", "Nemenyi CD", "runs counted once"};
  for (const RankTest& r : ranks) {
    const Metric m = r.metric;
    if (r.friedman.mean_ranks.empty()) continue;
    for (std::size_t i = 0; i < r.treatments.size(); ++i) {
      t.rows.push_back({metric_name(m), r.treatments[i], cell_fixed(r.friedman.mean_ranks[i], 3), std::to_string(r.blocks),
                        cell_fixed(r.friedman.statistic), cell_sci(r.friedman.p_value), cell_fixed(r.critical_difference, 3),
                        std::to_string(r.merged)});
    }
  }
  return t;
}

Leaderboard leaderboard(const RunSet& s, const ExperimentTests& tests, const VerdictSettings& v) {
  Leaderboard out;
  out.notes.push_back(family_note(s, "pairwise comparison", v) + ".");
  out.notes.push_back("The unit of analysis is the world: runs that share a world seed are one unit, so no test "
                      "treats dependent pairs as independent. Effects are paired and scale-free: per-world median "
                      "ratios of (x + 1), with 95% cluster-bootstrap intervals.");
  for (const RankTest& r : tests.ranks) {
    const Metric m = r.metric;
    if (r.friedman.mean_ranks.size() < 2) continue;
    std::vector<std::size_t> order(r.treatments.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return r.friedman.mean_ranks[a] < r.friedman.mean_ranks[b]; });
    TextTable ranks;
    ranks.caption = fmt::format("{} leaderboard of {}: Friedman mean ranks over {} worlds (chi2 = {}, p = {}), "
                                "Nemenyi CD = {}; {} runs identical to another's counted once",
                                metric_name(m), s.experiment, r.blocks, cell_fixed(r.friedman.statistic),
                                cell_sci(r.friedman.p_value), cell_fixed(r.critical_difference, 3), r.merged);
    ranks.header = {"place", "algorithm", "mean rank", "within the CD of the first"};
    const double best = r.friedman.mean_ranks[order.front()];
    for (std::size_t i = 0; i < order.size(); ++i) {
      const double mr = r.friedman.mean_ranks[order[i]];
      ranks.rows.push_back({std::to_string(i + 1), r.treatments[order[i]], cell_fixed(mr, 3),
                            mr - best <= r.critical_difference ? "yes" : "no"});
    }
    out.tables.push_back(std::move(ranks));
    TextTable verdicts;
    verdicts.caption = fmt::format("{} of {}: each pair's verdict within its group, the effect and its 95% interval",
                                   metric_name(m), s.experiment);
    verdicts.header = {"conditions", "first", "second", "verdict", "winner", "median ratio [95% CI]", "P(first lower) [95% CI]",
                       "p (Holm)"};
    for (const PairComparison& c : tests.pairs) {
      if (c.metric != m) continue;
      verdicts.rows.push_back({c.group, s.variants[c.a], s.variants[c.b], comparison_verdict_name(c.verdict), winner(s, c),
                               interval(c.effect.ratio), interval(c.effect.lower), cell_sci(c.effect.p_holm)});
      // Where the CD and the paired test disagree, say so and why.
      const std::size_t ta = treatment_of(r, c.a, c.group);
      const std::size_t tb = treatment_of(r, c.b, c.group);
      if (ta >= r.treatments.size() || tb >= r.treatments.size()) continue;
      const double gap = std::abs(r.friedman.mean_ranks[ta] - r.friedman.mean_ranks[tb]);
      const bool ranks_differ = gap > r.critical_difference;
      const bool paired_differ = c.verdict == Verdict::supported || c.verdict == Verdict::contradicted;
      if (ranks_differ == paired_differ) continue;
      out.notes.push_back(fmt::format(
          "{} {} and {} ({}): the mean ranks differ by {} {} the CD of {}, while the paired test says {}. {}",
          metric_name(m), s.variants[c.a], s.variants[c.b], c.group, cell_fixed(gap, 3), ranks_differ ? "beyond" : "within",
          cell_fixed(r.critical_difference, 3), comparison_verdict_name(c.verdict),
          ranks_differ ? "Ranks count only which is lower in each world; the paired verdict also needs the median "
                         "ratio's interval beyond the margin, so a consistent but small difference is not a win."
                       : "Nemenyi's CD guards all pairs of every treatment at once and sees only ranks among all of "
                         "them; the paired test compares the two alone, on the sizes of their per-world ratios."));
    }
    out.tables.push_back(std::move(verdicts));
  }
  return out;
}

}  // namespace swarmbench
