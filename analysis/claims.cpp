#include "analysis/claims.hpp"

#include <algorithm>
#include <array>
#include <tuple>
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
ClaimResult lower_than_rivals(const RunSet& s, Metric m, const char* id, const std::string& words,
                              const std::array<const char*, 2>& names, double alpha) {
  ClaimResult c{id, "", words, Verdict::not_tested, "", 0.0, 1.0, "", "", ""};
  const std::size_t h = s.variant(subject);
  const std::vector<std::size_t> rivals{s.variant(names[0]), s.variant(names[1])};
  if (h == s.variants.size() || rivals[0] == s.variants.size() || rivals[1] == s.variants.size()) {
    c.test = fmt::format("needs hbmo-tabu, {} and {} in one experiment", names[0], names[1]);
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
  c.test = fmt::format("paired Wilcoxon signed-rank vs {} and {} (z of the deciding pair: {}), Holm over 2", names[0],
                       names[1], s.variants[rivals[worst]]);
  c.statistic = tests[worst].z;
  c.p_value = adjusted[worst];
  c.effect = fmt::format("A(hbmo-tabu lower) = {} vs {}, {} vs {}", fixed(a_lower[0]), names[0], fixed(a_lower[1]),
                         names[1]);
  c.rows = fmt::format("{} (condition, run) pairs of {}, {}", pairs, m == Metric::atpd ? "TPD" : "AUTD", s.experiment);
  return c;
}

// A trend claim: `value` of the subject's runs rising (or falling) along `axis` with the
// other world axes fixed.
struct TrendClaim {
  const char* id;
  const char* words;
  WorldAxis axis;
  bool rising;        // the claimed direction
  const char* value;  // what is compared, in words
  double (*of)(const RunRecord&);
};

// Page's test over blocks (the other axes' values, run), levels in the claimed order.
ClaimResult trend(const RunSet& s, const TrendClaim& t, double alpha) {
  ClaimResult c{t.id, "", t.words, Verdict::not_tested, "", 0.0, 1.0, "", "", ""};
  const std::size_t h = s.variant(subject);
  if (h == s.variants.size()) {
    c.test = "needs hbmo-tabu";
    return c;
  }
  // cells[(other axes, run)][level] = the subject's value
  std::map<std::tuple<double, double, double, int>, std::map<double, double>> cells;
  const std::vector<double> levels = s.levels(t.axis);
  for (const RunRecord& r : s.runs) {
    if (r.variant != h) continue;
    const ConditionInfo& ci = s.conditions[r.condition];
    std::array<double, 3> others{ci.speed, ci.robots * 1.0, ci.obstacles * 1.0};  // in WorldAxis order
    others[static_cast<std::size_t>(t.axis)] = 0.0;
    const double level = axis_value(ci, t.axis);
    cells[{others[0], others[1], others[2], r.run}][level] = t.of(r);
  }
  std::vector<std::vector<double>> blocks;
  std::vector<double> level;
  std::vector<double> value;
  for (const auto& [key, row] : cells) {
    if (row.size() != levels.size()) continue;  // only complete rows of the grid
    std::vector<double> b;
    for (const auto& [v, x] : row) {
      b.push_back(x);
      level.push_back(v);
      value.push_back(x);
    }
    if (!t.rising) std::reverse(b.begin(), b.end());
    blocks.push_back(std::move(b));
  }
  const char* sym = axis_symbol(t.axis);
  if (levels.size() < 3 || blocks.size() < 2) {
    c.test = fmt::format("needs hbmo-tabu at 3 or more values of {} with the other world axes fixed", sym);
    return c;
  }
  const stats::Page claimed = stats::page_trend(blocks);
  for (auto& b : blocks) std::reverse(b.begin(), b.end());
  const stats::Page opposite = stats::page_trend(blocks);
  c.verdict = claimed.p_value < alpha    ? Verdict::supported
              : opposite.p_value < alpha ? Verdict::contradicted
                                         : Verdict::inconclusive;
  c.test = fmt::format("Page's trend test ({} along {}), hbmo-tabu's {} over {} = {}..{}",
                       t.rising ? "rising" : "falling", sym, t.value, sym, levels.front(), levels.back());
  c.statistic = claimed.z;
  c.p_value = c.verdict == Verdict::contradicted ? opposite.p_value : claimed.p_value;
  const bool constant = std::all_of(value.begin(), value.end(), [&](double x) { return x == value.front(); });
  c.effect = constant ? fmt::format("every {} is {}", t.value, fixed(value.front()))
                      : fmt::format("Spearman rho({}, {}) = {}", sym, t.value, fixed(stats::spearman(level, value).rho));
  c.rows = fmt::format("{} blocks (other axes, run) x {} levels, {}", blocks.size(), levels.size(), s.experiment);
  return c;
}

double per_robot_tpd(const RunRecord& r) { return metric_value(r, Metric::atpd_per_robot); }
double half_time(const RunRecord& r) { return r.t50; }
double capture_time(const RunRecord& r) { return r.capture_time; }

constexpr std::array<TrendClaim, 5> trend_claims{{
    {"C3", "ATPD does not decrease with n at fixed m", WorldAxis::robots, true, "per-robot TPD", per_robot_tpd},
    {"C4", "ATPD increases with m at fixed n", WorldAxis::obstacles, true, "per-robot TPD", per_robot_tpd},
    {"C5", "lower speed v, slower AUTD fall-off", WorldAxis::speed, false, "UTD half-time t50", half_time},
    {"C6", "more robots, slower AUTD fall-off", WorldAxis::robots, true, "UTD half-time t50", half_time},
    {"C7", "more obstacles, longer to reach the goals", WorldAxis::obstacles, true, "team capture time (censored at H)",
     capture_time},
}};

ClaimResult never_hit(const RunSet& s) {
  ClaimResult c{"C8", "", "no obstacle is ever hit", Verdict::not_tested, "", 0.0, 1.0, "", "", ""};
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
  c.effect = fmt::format("box collisions per run: {}; {} of {} runs collision-free", fixed(contacts / runs), runs - hit, runs);
  c.rows = fmt::format("{} hbmo-tabu runs, {}", runs, s.experiment);
  return c;
}

// The screen cost shared by every run of `s`, or NaN when they differ.
double shared_screen_cost(const RunSet& s) {
  double cost = std::numeric_limits<double>::quiet_NaN();
  for (const RunRecord& r : s.runs) {
    const double c = s.conditions[r.condition].screen_cost;
    if (std::isnan(cost)) cost = c;
    if (c != cost) return std::numeric_limits<double>::quiet_NaN();
  }
  return cost;
}

// A claim supported with the free screen (screen_cost = 0) but not at equal accounting
// (screen_cost = 1) on otherwise equal conditions holds only with the free screen.
void mark_free_screen_only(std::vector<ClaimResult>& claims, const std::vector<double>& screen_cost) {
  for (std::size_t i = 0; i < claims.size(); ++i) {
    if (screen_cost[i] != 0.0 || claims[i].verdict != Verdict::supported) continue;
    for (std::size_t j = 0; j < claims.size(); ++j) {
      if (screen_cost[j] != 1.0 || claims[j].id != claims[i].id || claims[j].claim != claims[i].claim ||
          label_without(claims[j].group, {"screen_cost="}, "") != label_without(claims[i].group, {"screen_cost="}, "") ||
          claims[j].verdict == Verdict::supported || claims[j].verdict == Verdict::not_tested) {
        continue;
      }
      claims[i].note = fmt::format("holds only with the free screen: {} at equal accounting (screen_cost=1)",
                                   verdict_name(claims[j].verdict));
      claims[j].note = "supported only with the free screen (screen_cost=0)";
    }
  }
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
  std::vector<double> screen_cost;  // per claim, its group's
  for (const std::string& group : all.groups()) {
    const RunSet s = all.only_group(group);
    std::vector<ClaimResult> claims{
        lower_than_rivals(s, Metric::atpd, "C1", "hbmo-tabu has lower ATPD than aco and pso", {"aco", "pso"}, alpha),
        lower_than_rivals(s, Metric::autd, "C2", "hbmo-tabu has lower AUTD than aco and pso", {"aco", "pso"}, alpha)};
    // The equal-information comparison, where the rivals have the screen too.
    if (s.variant("aco-tabu") < s.variants.size() && s.variant("pso-tabu") < s.variants.size()) {
      claims.push_back(lower_than_rivals(s, Metric::atpd, "C1", "equal information: lower ATPD than aco-tabu and pso-tabu",
                                         {"aco-tabu", "pso-tabu"}, alpha));
      claims.push_back(lower_than_rivals(s, Metric::autd, "C2", "equal information: lower AUTD than aco-tabu and pso-tabu",
                                         {"aco-tabu", "pso-tabu"}, alpha));
    }
    for (const TrendClaim& t : trend_claims) claims.push_back(trend(s, t, alpha));
    claims.push_back(never_hit(s));
    for (ClaimResult& c : claims) {
      c.group = group;
      screen_cost.push_back(shared_screen_cost(s));
      out.push_back(std::move(c));
    }
  }
  mark_free_screen_only(out, screen_cost);
  return out;
}

}  // namespace swarmbench
