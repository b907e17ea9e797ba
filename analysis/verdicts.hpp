#pragma once
// The verdict method of protocol §7, on plain numbers: independent units made from
// items that share world seeds, the paired scale-free effect of one algorithm against
// another with its cluster-bootstrap intervals, the trend effect of a claim along a
// world axis, Holm over a family, and the four verdicts. analysis/claims.hpp applies
// it to a results database's runs. Every function is pure and deterministic.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/statistics.hpp"
#include "analysis/verdict_settings.hpp"

namespace swarmbench {

// The offset c of a pair's log-ratio ln((a + c) / (b + c)), in distance units: the
// resolution below which a team's TPD is a perfect pursuit up to rounding.
inline constexpr double log_ratio_offset = 1.0;
double log_ratio(double a, double b);

// Items (pairs or blocks), each with the world seeds of its runs, joined into units:
// items sharing a seed, transitively, are one unit. Each unit lists its items in their
// given order; units are ordered by their smallest seed.
std::vector<std::vector<std::size_t>> units_of(const std::vector<std::vector<std::uint64_t>>& seeds);

enum class Verdict { supported, contradicted, negligible, inconclusive, not_tested };
const char* verdict_name(Verdict v);

// a against b over paired runs, from the units' values d (each the mean log-ratio of
// its pairs, in unit order). Below 1 and below 0.5: a lower.
// The p-values of one row of a family: significance (two-sided) and equivalence (TOST:
// the larger of its two one-sided p), raw and Holm-adjusted over the family.
struct Tested {
  double p = 1.0;
  double tost_p = 1.0;
  double p_holm = 1.0;  // set by adjust_family
  double tost_holm = 1.0;
};

struct PairedEffect : Tested {
  std::size_t units = 0;
  std::size_t pairs = 0;
  double z = 0.0;          // the signed-rank z of d: negative when a tends to be lower; p is 1 when every d is 0
  stats::Interval ratio;   // exp(median d) and its 95% interval
  stats::Interval lower;   // P(a lower): the share of d < 0, ties half
  double mde_ratio = 0.0;  // the median ratio below 1 detected with 80% power (NaN for < 2 units)
  double mde_lower = 0.0;  // and the probability of superiority
};
PairedEffect paired_effect(std::span<const double> d, std::size_t pairs, const VerdictSettings& v);

// A trend of hbmo-tabu's measure along an axis, from the units' rows (each the mean of
// its blocks' within-block mid-ranks, levels in the claimed order) and the units' mean
// within-block Spearman rho (positive: the claimed direction).
struct TrendEffect : Tested {  // p: twice the smaller one-sided p of Page's test, at most 1
  std::size_t units = 0;
  std::size_t blocks = 0;
  double z = 0.0;        // Page's, of the claimed order
  stats::Interval rho;   // the mean over units and its 95% interval
  double mde_rho = 0.0;  // detected with 80% power (NaN for < 2 units)
};
TrendEffect trend_effect(const std::vector<std::vector<double>>& unit_rows, std::span<const double> unit_rho,
                         std::size_t blocks, const VerdictSettings& v);

// Spearman's rho between positions 1..k and `values` (0 when `values` is constant).
double trend_rho(std::span<const double> values);

// Holm over one family, of the significance p-values and, apart, of the TOST ones.
void adjust_family(const std::vector<Tested*>& family);

// The verdict on "a is lower than b" (supported: a lower; contradicted: a higher),
// from the adjusted p-values (protocol §7.3).
Verdict paired_verdict(const PairedEffect& e, const VerdictSettings& v);
// The verdict on a trend in its claimed direction (protocol §7.4).
Verdict trend_verdict(const TrendEffect& e, const VerdictSettings& v);

}  // namespace swarmbench
