#include "analysis/claims.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include <fmt/format.h>

namespace swarmbench {
namespace {

constexpr const char* subject = "hbmo-tabu";

// A number to 3 significant digits.
std::string three_digits(double v) { return fmt::format("{:.3g}", v); }

// The pairs of variants a and b in `s` (one group): each (condition, run) where both
// ran, aggregated into units. d[u] is unit u's mean log-ratio of a over b.
struct Paired {
  std::vector<double> d;
  std::size_t pairs = 0;
};

Paired paired_units(const RunSet& s, std::size_t a, std::size_t b, Metric m) {
  std::map<std::pair<std::size_t, int>, std::array<const RunRecord*, 2>> cells;
  for (const RunRecord& r : s.runs) {
    if (r.variant == a) cells[{r.condition, r.run}][0] = &r;
    if (r.variant == b) cells[{r.condition, r.run}][1] = &r;
  }
  std::vector<double> ratio;
  std::vector<std::vector<std::uint64_t>> seeds;
  for (const auto& [key, runs] : cells) {
    if (runs[0] == nullptr || runs[1] == nullptr) continue;
    ratio.push_back(log_ratio(metric_value(*runs[0], m), metric_value(*runs[1], m)));
    seeds.push_back({runs[0]->world_seed, runs[1]->world_seed});
  }
  Paired p;
  p.pairs = ratio.size();
  for (const auto& unit : units_of(seeds)) {
    double sum = 0.0;
    for (const std::size_t i : unit) sum += ratio[i];
    p.d.push_back(sum / static_cast<double>(unit.size()));
  }
  return p;
}

std::string unit_words(std::size_t units, std::size_t items, const char* item) {
  return fmt::format("{} worlds (units: runs sharing a world seed), {} {}", units, items, item);
}

std::string ratio_words(const PairedEffect& e, const std::string& a, const std::string& b) {
  return fmt::format("median ratio {}/{} {} [{}, {}]; P({} lower) {} [{}, {}]", a, b, three_digits(e.ratio.estimate),
                     three_digits(e.ratio.lo), three_digits(e.ratio.hi), a, three_digits(e.lower.estimate),
                     three_digits(e.lower.lo), three_digits(e.lower.hi));
}

// C1/C2: the subject lower than each rival, one row per rival.
std::vector<ClaimResult> lower_than_rivals(const RunSet& s, Metric m, const char* id, const std::string& words,
                                           const std::array<const char*, 2>& names, const VerdictSettings& v) {
  const std::size_t h = s.variant(subject);
  std::vector<ClaimResult> out;
  for (const char* name : names) {
    ClaimResult c;
    c.id = id;
    c.claim = words;
    c.rival = name;
    const std::size_t r = s.variant(name);
    if (h == s.variants.size() || r == s.variants.size()) {
      c.test = fmt::format("needs hbmo-tabu, {} and {} in one experiment", names[0], names[1]);
      out.push_back(c);
      continue;
    }
    const Paired p = paired_units(s, h, r, m);
    if (p.d.empty()) {
      c.test = fmt::format("hbmo-tabu and {} share no (condition, run) pair", name);
      out.push_back(c);
      continue;
    }
    c.paired = paired_effect(p.d, p.pairs, v);
    c.test = "Wilcoxon signed-rank of the worlds' log-ratios (two-sided), TOST within the margin";
    c.unit = unit_words(p.d.size(), p.pairs, "(condition, run) pairs");
    c.effect = ratio_words(*c.paired, subject, name);
    c.rows = fmt::format("{} of {}, {}", m == Metric::atpd ? "TPD" : "AUTD", s.experiment, c.unit);
    out.push_back(c);
  }
  return out;
}

// A trend claim: `of` of the subject's runs rising (or falling) along `axis` with the
// other world axes fixed.
struct TrendClaim {
  const char* id;
  const char* words;
  WorldAxis axis;
  bool rising;        // the claimed direction
  const char* value;  // what is compared, in words
  double (*of)(const RunRecord&, const ConditionInfo&);
};

// The subject's (variant h's) complete rows of the grid along `t.axis`: per (other world
// axes, run) the measure at every level, in the claimed order, and the rows' world seeds.
void trend_blocks(const RunSet& s, const TrendClaim& t, std::size_t h, std::vector<std::vector<double>>& blocks,
                  std::vector<std::vector<std::uint64_t>>& seeds) {
  // cells[(other axes, run)][level] = the subject's run
  std::map<std::tuple<double, double, double, int>, std::map<double, const RunRecord*>> cells;
  const std::size_t levels = s.levels(t.axis).size();
  for (const RunRecord& r : s.runs) {
    if (r.variant != h) continue;
    const ConditionInfo& ci = s.conditions[r.condition];
    std::array<double, 3> others{ci.speed, ci.robots * 1.0, ci.obstacles * 1.0};  // in WorldAxis order
    others[static_cast<std::size_t>(t.axis)] = 0.0;
    cells[{others[0], others[1], others[2], r.run}][axis_value(ci, t.axis)] = &r;
  }
  for (const auto& [key, row] : cells) {
    if (row.size() != levels) continue;  // only complete rows of the grid
    std::vector<double> b;
    std::vector<std::uint64_t> w;
    for (const auto& [level, r] : row) {
      b.push_back(t.of(*r, s.conditions[r->condition]));
      w.push_back(r->world_seed);
    }
    if (!t.rising) std::reverse(b.begin(), b.end());
    blocks.push_back(std::move(b));
    seeds.push_back(std::move(w));
  }
}

// A trend claim judged on the subject's runs: Page's test over the worlds' mean
// within-block ranks, TOST of the worlds' mean rho.
ClaimResult judge_trend(const RunSet& s, const TrendClaim& t, const VerdictSettings& v) {
  ClaimResult c;
  c.id = t.id;
  c.claim = t.words;
  const std::size_t h = s.variant(subject);
  if (h == s.variants.size()) {
    c.test = "needs hbmo-tabu";
    return c;
  }
  const std::vector<double> levels = s.levels(t.axis);
  std::vector<std::vector<double>> blocks;
  std::vector<std::vector<std::uint64_t>> seeds;
  trend_blocks(s, t, h, blocks, seeds);
  const char* sym = axis_symbol(t.axis);
  const std::vector<std::vector<std::size_t>> units = units_of(seeds);
  if (levels.size() < 3 || units.size() < 2) {
    c.test = fmt::format("needs hbmo-tabu at 3 or more values of {} with the other world axes fixed, in 2 or more worlds", sym);
    return c;
  }
  std::vector<std::vector<double>> rows;
  std::vector<double> rho;
  for (const auto& unit : units) {
    std::vector<double> row(levels.size(), 0.0);
    double r = 0.0;
    for (const std::size_t i : unit) {
      const std::vector<double> ranks = stats::mid_ranks(blocks[i]);
      for (std::size_t k = 0; k < row.size(); ++k) row[k] += ranks[k];
      r += trend_rho(blocks[i]);
    }
    for (double& x : row) x /= static_cast<double>(unit.size());
    rows.push_back(std::move(row));
    rho.push_back(r / static_cast<double>(unit.size()));
  }
  c.trend = trend_effect(rows, rho, blocks.size(), v);
  c.test = fmt::format("Page's trend test ({} along {}, two-sided) over the worlds' mean within-block ranks of "
                       "hbmo-tabu's {}, {} = {}..{}; TOST of rho within the margin",
                       t.rising ? "rising" : "falling", sym, t.value, sym, levels.front(), levels.back());
  c.unit = unit_words(units.size(), blocks.size(), "blocks (other axes, run)");
  c.effect = fmt::format("within-block Spearman rho (claimed direction) {} [{}, {}]", three_digits(c.trend->rho.estimate),
                         three_digits(c.trend->rho.lo), three_digits(c.trend->rho.hi));
  c.rows = fmt::format("{} x {} levels, {}", c.unit, levels.size(), s.experiment);
  return c;
}

double per_robot_tpd(const RunRecord& r, const ConditionInfo&) { return metric_value(r, Metric::atpd_per_robot); }
double half_time_distance(const RunRecord& r, const ConditionInfo& c) { return r.t50 * c.speed; }
double half_time(const RunRecord& r, const ConditionInfo&) { return r.t50; }
double capture_time(const RunRecord& r, const ConditionInfo&) { return r.capture_time; }

constexpr std::array<TrendClaim, 5> trend_claims{{
    {"C3", "ATPD does not decrease with n at fixed m", WorldAxis::robots, true, "per-robot TPD", per_robot_tpd},
    {"C4", "ATPD increases with m at fixed n", WorldAxis::obstacles, true, "per-robot TPD", per_robot_tpd},
    {"C5", "lower speed v, slower AUTD fall-off", WorldAxis::speed, false, "UTD half-time times v (t50 v)",
     half_time_distance},
    {"C6", "more robots, slower AUTD fall-off", WorldAxis::robots, true, "UTD half-time t50", half_time},
    {"C7", "more obstacles, longer to reach the goals", WorldAxis::obstacles, true, "team capture time (censored at H)",
     capture_time},
}};

// C8 on the subject's runs: one with a box collision is a counterexample.
ClaimResult never_hit(const RunSet& s) {
  ClaimResult c;
  c.id = "C8";
  c.claim = "no obstacle is ever hit";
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
  c.verdict = c.claim_verdict = hit > 0 ? Verdict::contradicted : Verdict::supported;
  c.test = "count of hbmo-tabu runs with a box collision (one is a counterexample)";
  c.effect = fmt::format("{} runs with a box collision; box collisions per run: {}; {} of {} runs collision-free", hit,
                         three_digits(contacts / runs), runs - hit, runs);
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

void add_note(ClaimResult& c, const std::string& note) { c.note += (c.note.empty() ? "" : "; ") + note; }

// Each row's verdict from the adjusted p-values, then each claim's over its rows:
// contradicted when any row is, supported when all are, negligible when any is.
void decide_verdicts(std::vector<ClaimResult>& rows, const VerdictSettings& v) {
  for (ClaimResult& c : rows) {
    if (c.paired) c.verdict = paired_verdict(*c.paired, v);
    if (c.trend) c.verdict = trend_verdict(*c.trend, v);
  }
  for (ClaimResult& c : rows) {
    if (!c.paired && !c.trend) continue;
    std::vector<Verdict> mine;
    for (const ClaimResult& o : rows) {
      if (o.id == c.id && o.group == c.group && o.claim == c.claim) mine.push_back(o.verdict);
    }
    auto any = [&](Verdict x) { return std::find(mine.begin(), mine.end(), x) != mine.end(); };
    c.claim_verdict = any(Verdict::not_tested)     ? Verdict::not_tested
                      : any(Verdict::contradicted) ? Verdict::contradicted
                      : std::all_of(mine.begin(), mine.end(), [](Verdict x) { return x == Verdict::supported; })
                          ? Verdict::supported
                      : any(Verdict::negligible) ? Verdict::negligible
                                                 : Verdict::inconclusive;
  }
  // A contradicted claim names its strongest contradiction.
  for (ClaimResult& c : rows) {
    if (c.claim_verdict != Verdict::contradicted || !c.paired) continue;
    const ClaimResult* strongest = nullptr;
    for (const ClaimResult& o : rows) {
      if (o.id != c.id || o.group != c.group || o.claim != c.claim || o.verdict != Verdict::contradicted) continue;
      if (strongest == nullptr || o.paired->p_holm < strongest->paired->p_holm) strongest = &o;
    }
    add_note(c, fmt::format("strongest contradiction: against {} (Holm p = {})", strongest->rival,
                            three_digits(strongest->paired->p_holm)));
  }
}

// A claim supported with the free screen (screen_cost = 0) but not at equal accounting
// (screen_cost = 1) on otherwise equal conditions holds only with the free screen.
void mark_free_screen_only(std::vector<ClaimResult>& claims, const std::vector<double>& screen_cost) {
  for (std::size_t i = 0; i < claims.size(); ++i) {
    if (screen_cost[i] != 0.0 || claims[i].claim_verdict != Verdict::supported) continue;
    for (std::size_t j = 0; j < claims.size(); ++j) {
      if (screen_cost[j] != 1.0 || claims[j].id != claims[i].id || claims[j].claim != claims[i].claim ||
          claims[j].rival != claims[i].rival ||
          label_without(claims[j].group, {"screen_cost="}, "") != label_without(claims[i].group, {"screen_cost="}, "") ||
          claims[j].claim_verdict == Verdict::supported || claims[j].claim_verdict == Verdict::not_tested) {
        continue;
      }
      add_note(claims[i], fmt::format("holds only with the free screen: {} at equal accounting (screen_cost=1)",
                                      verdict_name(claims[j].claim_verdict)));
      add_note(claims[j], "supported only with the free screen (screen_cost=0)");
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

const char* comparison_verdict_name(Verdict v) {
  switch (v) {
    case Verdict::supported: return "first lower";
    case Verdict::contradicted: return "second lower";
    default: return verdict_name(v);
  }
}

std::vector<PairComparison> compare_all_pairs(const RunSet& all, const VerdictSettings& v) {
  std::vector<PairComparison> out;
  for (const std::string& group : all.groups()) {
    const RunSet s = all.only_group(group);
    for (const Metric m : {Metric::atpd, Metric::autd}) {
      for (std::size_t a = 0; a < s.variants.size(); ++a) {
        for (std::size_t b = a + 1; b < s.variants.size(); ++b) {
          const Paired p = paired_units(s, a, b, m);
          if (p.d.empty()) continue;
          out.push_back({m, group, a, b, paired_effect(p.d, p.pairs, v), Verdict::inconclusive});
        }
      }
    }
  }
  std::vector<Tested*> family;
  for (PairComparison& c : out) family.push_back(&c.effect);
  adjust_family(family);
  for (PairComparison& c : out) c.verdict = paired_verdict(c.effect, v);
  return out;
}

std::vector<ClaimResult> judge_claims(const RunSet& all, const VerdictSettings& v) {
  validate(v);
  std::vector<ClaimResult> out;
  std::vector<double> screen_cost;  // per row, its group's
  for (const std::string& group : all.groups()) {
    const RunSet s = all.only_group(group);
    std::vector<ClaimResult> rows;
    auto add = [&](std::vector<ClaimResult> more) {
      for (ClaimResult& c : more) rows.push_back(std::move(c));
    };
    add(lower_than_rivals(s, Metric::atpd, "C1", "hbmo-tabu has lower ATPD than aco and pso", {"aco", "pso"}, v));
    add(lower_than_rivals(s, Metric::autd, "C2", "hbmo-tabu has lower AUTD than aco and pso", {"aco", "pso"}, v));
    // The equal-information comparison, where the rivals have the screen too.
    if (s.variant("aco-tabu") < s.variants.size() && s.variant("pso-tabu") < s.variants.size()) {
      add(lower_than_rivals(s, Metric::atpd, "C1", "equal information: lower ATPD than aco-tabu and pso-tabu",
                            {"aco-tabu", "pso-tabu"}, v));
      add(lower_than_rivals(s, Metric::autd, "C2", "equal information: lower AUTD than aco-tabu and pso-tabu",
                            {"aco-tabu", "pso-tabu"}, v));
    }
    for (const TrendClaim& t : trend_claims) rows.push_back(judge_trend(s, t, v));
    rows.push_back(never_hit(s));
    for (ClaimResult& c : rows) {
      c.group = group;
      screen_cost.push_back(shared_screen_cost(s));
      out.push_back(std::move(c));
    }
  }
  // One family: every claim row with a test, paired and trend alike.
  std::vector<Tested*> family;
  for (ClaimResult& c : out) {
    if (c.paired) family.push_back(&*c.paired);
    if (c.trend) family.push_back(&*c.trend);
  }
  adjust_family(family);
  decide_verdicts(out, v);
  mark_free_screen_only(out, screen_cost);
  return out;
}

}  // namespace swarmbench
