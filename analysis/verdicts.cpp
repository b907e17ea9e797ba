#include "analysis/verdicts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>

#include <boost/math/distributions/normal.hpp>

#include "core/error.hpp"

namespace swarmbench {
namespace {

constexpr std::size_t resamples = 2000;
constexpr std::uint64_t bootstrap_seed = 1;
constexpr double power = 0.8;

double normal_quantile(double p) { return boost::math::quantile(boost::math::normal(), p); }

// z(1 - alpha/2) + z(power): the shift, in standard errors, that 80% power needs.
double power_shift(const VerdictSettings& v) { return normal_quantile(1.0 - v.alpha / 2.0) + normal_quantile(power); }

double sample_sd(std::span<const double> x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double ss = 0.0;
  for (const double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double mean(std::span<const double> x) { return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size()); }

double share_below_zero(std::span<const double> d) {
  double s = 0.0;
  for (const double v : d) s += v < 0.0 ? 1.0 : v == 0.0 ? 0.5 : 0.0;
  return s / static_cast<double>(d.size());
}

// The 95% percentile interval of each statistic over the same cluster resamples.
template <typename... Statistic>
std::array<std::pair<double, double>, sizeof...(Statistic)> bootstrap(std::span<const double> x, double level,
                                                                    Statistic... statistic) {
  constexpr std::size_t k = sizeof...(Statistic);
  std::array<std::vector<double>, k> values;
  std::vector<double> resample(x.size());
  for (std::size_t b = 0; b < resamples; ++b) {
    for (std::size_t i = 0; i < x.size(); ++i) resample[i] = x[stats::resample_index(bootstrap_seed, b, i, x.size())];
    std::size_t j = 0;
    ((values[j++].push_back(statistic(std::span<const double>(resample)))), ...);
  }
  std::array<std::pair<double, double>, k> out;
  for (std::size_t j = 0; j < k; ++j) {
    std::sort(values[j].begin(), values[j].end());
    out[j] = {stats::quantile_sorted(values[j], 0.5 * (1.0 - level)), stats::quantile_sorted(values[j], 0.5 * (1.0 + level))};
  }
  return out;
}

// The two-sided significance and TOST p-values of values x against 0 within +-margin.
std::pair<double, double> location_tests(std::span<const double> x, double margin, double& z) {
  double p = 1.0;
  z = 0.0;
  if (std::any_of(x.begin(), x.end(), [](double v) { return v != 0.0; })) {
    const std::vector<double> zero(x.size(), 0.0);
    const stats::SignedRank t = stats::wilcoxon_signed_rank(x, zero);
    p = t.p_value;
    z = t.z;
  }
  std::vector<double> below(x.begin(), x.end());
  std::vector<double> above(x.begin(), x.end());
  for (double& v : below) v -= margin;
  for (double& v : above) v += margin;
  return {p, std::max(stats::signed_rank_p_below(below), stats::signed_rank_p_above(above))};
}

}  // namespace

double log_ratio(double a, double b) {
  if (!(a >= 0.0 && b >= 0.0)) throw Error("log ratio: a value is negative or not a number");
  return std::log((a + log_ratio_offset) / (b + log_ratio_offset));
}

std::vector<std::vector<std::size_t>> units_of(const std::vector<std::vector<std::uint64_t>>& seeds) {
  std::vector<std::size_t> parent(seeds.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::uint64_t, std::size_t> owner;  // a seed's first item
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    for (const std::uint64_t s : seeds[i]) {
      const auto [it, fresh] = owner.try_emplace(s, i);
      if (!fresh) parent[root(i)] = root(it->second);
    }
  }
  std::map<std::size_t, std::vector<std::size_t>> members;
  std::map<std::size_t, std::uint64_t> smallest;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::size_t r = root(i);
    members[r].push_back(i);
    for (const std::uint64_t s : seeds[i]) {
      const auto [it, fresh] = smallest.try_emplace(r, s);
      if (!fresh) it->second = std::min(it->second, s);
    }
  }
  std::vector<std::pair<std::uint64_t, std::size_t>> order;
  for (const auto& [r, items] : members) {
    const auto it = smallest.find(r);
    order.emplace_back(it == smallest.end() ? std::numeric_limits<std::uint64_t>::max() : it->second, r);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::vector<std::size_t>> out;
  for (const auto& [seed, r] : order) out.push_back(members[r]);
  return out;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::supported: return "supported";
    case Verdict::contradicted: return "contradicted";
    case Verdict::negligible: return "negligible";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::not_tested: return "not tested";
  }
  return "?";
}

PairedEffect paired_effect(std::span<const double> d, std::size_t pairs, const VerdictSettings& v) {
  if (d.empty()) throw Error("paired effect: no unit");
  PairedEffect e;
  e.units = d.size();
  e.pairs = pairs;
  std::tie(e.p, e.tost_p) = location_tests(d, std::log1p(v.margin), e.z);
  const double level = 1.0 - v.alpha;
  const auto [median_ci, lower_ci] =
      bootstrap(d, level, [](std::span<const double> x) { return stats::median(x); }, share_below_zero);
  e.ratio = {std::exp(stats::median(d)), std::exp(median_ci.first), std::exp(median_ci.second)};
  e.lower = {share_below_zero(d), lower_ci.first, lower_ci.second};
  const double n = static_cast<double>(d.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // The signed-rank test's efficiency against the t test is 3 / pi for normal data.
  e.mde_ratio = d.size() < 2 ? nan : std::exp(-power_shift(v) * sample_sd(d) * std::sqrt(M_PI / 3.0) / std::sqrt(n));
  e.mde_lower = d.size() < 2 ? nan : 0.5 + power_shift(v) / (2.0 * std::sqrt(n));
  return e;
}

double trend_rho(std::span<const double> values) {
  if (std::all_of(values.begin(), values.end(), [&](double x) { return x == values.front(); })) return 0.0;
  std::vector<double> position(values.size());
  std::iota(position.begin(), position.end(), 1.0);
  return stats::spearman(position, values).rho;
}

TrendEffect trend_effect(const std::vector<std::vector<double>>& unit_rows, std::span<const double> unit_rho,
                         std::size_t blocks, const VerdictSettings& v) {
  if (unit_rows.size() != unit_rho.size() || unit_rows.empty()) throw Error("trend effect: rows and rho differ");
  TrendEffect e;
  e.units = unit_rows.size();
  e.blocks = blocks;
  if (unit_rows.size() >= 2) {
    const stats::Page claimed = stats::page_trend(unit_rows);
    std::vector<std::vector<double>> reversed = unit_rows;
    for (auto& row : reversed) std::reverse(row.begin(), row.end());
    const stats::Page opposite = stats::page_trend(reversed);
    e.z = claimed.z;
    e.p = std::min(1.0, 2.0 * std::min(claimed.p_value, opposite.p_value));
  }
  double unused_z = 0.0;
  e.tost_p = location_tests(unit_rho, v.rho_margin, unused_z).second;
  const auto [rho_ci] = bootstrap(unit_rho, 1.0 - v.alpha, [](std::span<const double> x) { return mean(x); });
  e.rho = {mean(unit_rho), rho_ci.first, rho_ci.second};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.mde_rho = unit_rho.size() < 2 ? nan : power_shift(v) * sample_sd(unit_rho) / std::sqrt(static_cast<double>(unit_rho.size()));
  return e;
}

void adjust_family(const std::vector<Tested*>& family) {
  std::vector<double> p;
  std::vector<double> tost;
  for (const Tested* e : family) {
    p.push_back(e->p);
    tost.push_back(e->tost_p);
  }
  const std::vector<double> p_adjusted = stats::holm(p);
  const std::vector<double> tost_adjusted = stats::holm(tost);
  for (std::size_t i = 0; i < family.size(); ++i) {
    family[i]->p_holm = p_adjusted[i];
    family[i]->tost_holm = tost_adjusted[i];
  }
}

Verdict paired_verdict(const PairedEffect& e, const VerdictSettings& v) {
  const bool significant = e.p_holm < v.alpha;
  if (significant && e.z < 0.0 && e.ratio.hi < 1.0 / (1.0 + v.margin)) return Verdict::supported;
  if (significant && e.z > 0.0 && e.ratio.lo > 1.0 + v.margin) return Verdict::contradicted;
  if (e.tost_holm < v.alpha / 2.0) return Verdict::negligible;
  return Verdict::inconclusive;
}

Verdict trend_verdict(const TrendEffect& e, const VerdictSettings& v) {
  const bool significant = e.p_holm < v.alpha;
  if (significant && e.z > 0.0 && e.rho.lo > v.rho_margin) return Verdict::supported;
  if (significant && e.z < 0.0 && e.rho.hi < -v.rho_margin) return Verdict::contradicted;
  if (e.tost_holm < v.alpha / 2.0) return Verdict::negligible;
  return Verdict::inconclusive;
}

}  // namespace swarmbench
