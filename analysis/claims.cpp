#include "analysis/claims.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

namespace swarmbench {
namespace {

constexpr const char* subject = "hbmo-tabu";

// values[block][variant], NaN where the block lacks that variant's run; a block is a
// (condition, run) pair, numbered in the order first seen.
struct Blocks {
  std::vector<std::vector<double>> values;
  std::vector<std::size_t> condition;  // per block
};

Blocks blocks_of(const RunSet& s, Metric m) {
  Blocks b;
  std::map<std::pair<std::size_t, int>, std::size_t> index;
  for (const RunRecord& r : s.runs) {
    const auto [it, fresh] = index.try_emplace({r.condition, r.run}, b.values.size());
    if (fresh) {
      b.values.emplace_back(s.variants.size(), std::numeric_limits<double>::quiet_NaN());
      b.condition.push_back(r.condition);
    }
    b.values[it->second][r.variant] = metric_value(r, m);
  }
  return b;
}

void paired(const Blocks& b, std::size_t va, std::size_t vb, std::vector<double>& x, std::vector<double>& y) {
  x.clear();
  y.clear();
  for (const auto& row : b.values) {
    if (std::isnan(row[va]) || std::isnan(row[vb])) continue;
    x.push_back(row[va]);
    y.push_back(row[vb]);
  }
}

std::string fixed(double v) { return fmt::format("{:.3g}", v); }

// C1/C2: the subject lower than each rival, Holm over the rivals.
ClaimResult lower_than_rivals(const RunSet& s, Metric m, const char* id, const char* words, double alpha) {
  ClaimResult c{id, "", words, Verdict::not_tested, "", 0.0, 1.0, "", ""};
  const std::size_t h = s.variant(subject);
  const std::vector<std::size_t> rivals{s.variant("aco"), s.variant("pso")};
  if (h == s.variants.size() || rivals[0] == s.variants.size() || rivals[1] == s.variants.size()) {
    c.test = "needs hbmo-tabu, aco and pso in one experiment";
    return c;
  }
  const Blocks b = blocks_of(s, m);
  std::vector<stats::SignedRank> tests;
  std::vector<double> p;
  std::vector<double> a_lower;
  std::vector<double> x;
  std::vector<double> y;
  std::size_t pairs = 0;
  for (const std::size_t r : rivals) {
    paired(b, h, r, x, y);
    if (x.empty()) {
      c.test = "hbmo-tabu and a rival share no (condition, run) pair";
      return c;
    }
    pairs = x.size();
    tests.push_back(stats::wilcoxon_signed_rank(x, y));
    p.push_back(tests.back().p_value);
    a_lower.push_back(stats::vargha_delaney_a(y, x));
  }
  const std::vector<double> adjusted = stats::holm(p);
  const bool all_lower = std::all_of(tests.begin(), tests.end(), [](const auto& t) { return t.z < 0.0; });
  const bool all_significant = std::all_of(adjusted.begin(), adjusted.end(), [&](double q) { return q < alpha; });
  std::size_t worst = adjusted[0] >= adjusted[1] ? 0 : 1;
  c.verdict = all_lower && all_significant ? Verdict::supported : Verdict::inconclusive;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    if (tests[i].z > 0.0 && adjusted[i] < alpha) {
      c.verdict = Verdict::contradicted;
      worst = i;
    }
  }
  c.test = fmt::format("paired Wilcoxon signed-rank vs aco and pso (z of the deciding pair: {}), Holm over 2",
                       s.variants[rivals[worst]]);
  c.statistic = tests[worst].z;
  c.p_value = adjusted[worst];
  c.effect = fmt::format("A(hbmo-tabu lower) = {} vs aco, {} vs pso", fixed(a_lower[0]), fixed(a_lower[1]));
  c.rows = fmt::format("{} (problem, run) pairs of {}, {}", pairs, m == Metric::atpd ? "TPD" : "AUTD", s.experiment);
  return c;
}

// C3/C4: the subject's value rising along `along` (robots or obstacles) with the other
// fixed, by Page's test over blocks (the other's value, run).
ClaimResult trend(const RunSet& s, bool along_robots, const char* id, const char* words, double alpha) {
  ClaimResult c{id, "", words, Verdict::not_tested, "", 0.0, 1.0, "", ""};
  const std::size_t h = s.variant(subject);
  if (h == s.variants.size()) {
    c.test = "needs hbmo-tabu";
    return c;
  }
  // cell[(fixed value, run)][varied value] = the subject's per-robot TPD
  std::map<std::pair<int, int>, std::map<int, double>> cells;
  std::set<int> varied;
  for (const RunRecord& r : s.runs) {
    if (r.variant != h) continue;
    const ConditionInfo& ci = s.conditions[r.condition];
    const int v = along_robots ? ci.robots : ci.obstacles;
    const int f = along_robots ? ci.obstacles : ci.robots;
    cells[{f, r.run}][v] = metric_value(r, Metric::atpd_per_robot);
    varied.insert(v);
  }
  std::vector<std::vector<double>> blocks;
  std::vector<double> level;
  std::vector<double> value;
  for (const auto& [key, row] : cells) {
    if (row.size() != varied.size()) continue;  // only complete rows of the grid
    std::vector<double> b;
    for (const auto& [v, x] : row) {
      b.push_back(x);
      level.push_back(v);
      value.push_back(x);
    }
    blocks.push_back(std::move(b));
  }
  if (varied.size() < 2 || blocks.size() < 2) {
    c.test = fmt::format("needs hbmo-tabu on a grid of at least 2 values of {} at a fixed {}",
                         along_robots ? "n" : "m", along_robots ? "m" : "n");
    return c;
  }
  const stats::Page up = stats::page_trend(blocks);
  for (auto& b : blocks) std::reverse(b.begin(), b.end());
  const stats::Page down = stats::page_trend(blocks);
  c.verdict = up.p_value < alpha ? Verdict::supported : down.p_value < alpha ? Verdict::contradicted : Verdict::inconclusive;
  c.test = fmt::format("Page's trend test, hbmo-tabu's per-robot TPD over {} = {}..{}", along_robots ? "n" : "m",
                       *varied.begin(), *varied.rbegin());
  c.statistic = up.z;
  c.p_value = c.verdict == Verdict::contradicted ? down.p_value : up.p_value;
  c.effect = fmt::format("Spearman rho = {}", fixed(stats::spearman(level, value).rho));
  c.rows = fmt::format("{} blocks ({}, run) x {} levels, {}", blocks.size(), along_robots ? "m" : "n", varied.size(),
                       s.experiment);
  return c;
}

ClaimResult never_hit(const RunSet& s) {
  ClaimResult c{"C8", "", "no obstacle is ever hit", Verdict::not_tested, "", 0.0, 1.0, "", ""};
  const std::size_t h = s.variant(subject);
  if (h == s.variants.size()) {
    c.test = "needs hbmo-tabu";
    return c;
  }
  std::size_t runs = 0;
  std::size_t hit = 0;
  double contacts = 0.0;
  for (const RunRecord& r : s.runs) {
    if (r.variant != h) continue;
    ++runs;
    hit += r.box_blocked + r.box_swept > 0 ? 1 : 0;
    contacts += r.box_blocked + r.box_swept;
  }
  c.verdict = hit > 0 ? Verdict::contradicted : Verdict::supported;
  c.test = "count of hbmo-tabu runs with a box collision (one is a counterexample)";
  c.statistic = static_cast<double>(hit);
  c.p_value = std::numeric_limits<double>::quiet_NaN();
  c.effect = fmt::format("{} box collisions per run; {} of {} runs collision-free", fixed(contacts / runs), runs - hit, runs);
  c.rows = fmt::format("{} hbmo-tabu runs, {}", runs, s.experiment);
  return c;
}

ClaimResult needs_curves(const char* id, const char* words) {
  return {id, "", words, Verdict::not_tested, "needs UTD(t) curves over a varied speed, n or m (the figure specs); not in this report yet",
          0.0, std::numeric_limits<double>::quiet_NaN(), "", ""};
}

}  // namespace

const char* metric_name(Metric m) {
  switch (m) {
    case Metric::atpd: return "ATPD";
    case Metric::autd: return "AUTD";
    case Metric::atpd_per_robot: return "ATPD per robot";
  }
  return "?";
}

double metric_value(const RunRecord& r, Metric m) {
  switch (m) {
    case Metric::atpd: return r.tpd;
    case Metric::autd: return r.autd;
    case Metric::atpd_per_robot: return r.robots > 0 ? r.tpd / r.robots : 0.0;
  }
  return 0.0;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::supported: return "supported";
    case Verdict::contradicted: return "contradicted";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::not_tested: return "not tested";
  }
  return "?";
}

std::vector<PairComparison> compare_all_pairs(const RunSet& s, Metric metric) {
  const Blocks b = blocks_of(s, metric);
  std::vector<PairComparison> out;
  std::vector<double> x;
  std::vector<double> y;
  for (std::size_t a = 0; a < s.variants.size(); ++a) {
    for (std::size_t c = a + 1; c < s.variants.size(); ++c) {
      paired(b, a, c, x, y);
      const bool any_difference = !x.empty() && x != y;
      if (!any_difference) continue;
      out.push_back({metric, a, c, stats::wilcoxon_signed_rank(x, y), 1.0, stats::vargha_delaney_a(y, x)});
    }
  }
  std::vector<double> p;
  for (const auto& c : out) p.push_back(c.test.p_value);
  const std::vector<double> adjusted = stats::holm(p);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].p_holm = adjusted[i];
  return out;
}

RankTest rank_variants(const RunSet& s, Metric metric) {
  RankTest t;
  t.metric = metric;
  std::vector<std::vector<double>> complete;
  for (const auto& row : blocks_of(s, metric).values) {
    if (std::none_of(row.begin(), row.end(), [](double v) { return std::isnan(v); })) complete.push_back(row);
  }
  t.blocks = complete.size();
  if (s.variants.size() < 2 || complete.size() < 2) return t;
  t.friedman = stats::friedman(complete);
  t.critical_difference = stats::nemenyi_critical_difference(static_cast<int>(s.variants.size()), complete.size());
  return t;
}

std::vector<ClaimResult> judge_claims(const RunSet& all, double alpha) {
  std::vector<ClaimResult> out;
  for (const std::string& group : all.groups()) {
    const RunSet s = all.only_group(group);
    std::vector<ClaimResult> claims{
        lower_than_rivals(s, Metric::atpd, "C1", "hbmo-tabu has lower ATPD than aco and pso", alpha),
        lower_than_rivals(s, Metric::autd, "C2", "hbmo-tabu has lower AUTD than aco and pso", alpha),
        trend(s, true, "C3", "ATPD does not decrease with n at fixed m", alpha),
        trend(s, false, "C4", "ATPD increases with m at fixed n", alpha),
        needs_curves("C5", "lower speed v, slower AUTD fall-off"),
        needs_curves("C6", "more robots, slower AUTD fall-off"),
        needs_curves("C7", "more obstacles, longer to reach the goals"),
        never_hit(s)};
    for (ClaimResult& c : claims) {
      c.group = group;
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace swarmbench
