#pragma once
// The tests the comparison literature uses (Derrac et al. 2011; Demšar 2006), each
// defined to match SciPy's function named beside it, so that a value can be checked
// against an independent implementation (tests/fixtures/statistics.toml, made by
// tests/fixtures/make_statistics_fixtures.py). Distributions come from Boost.Math.
// All functions are pure; inputs must be finite (Error otherwise).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace swarmbench::stats {

// Ranks 1..n, ties sharing the mean of their ranks (scipy.stats.rankdata).
std::vector<double> mid_ranks(std::span<const double> x);

struct SignedRank {
  std::size_t n = 0;     // pairs with a nonzero difference
  double w_plus = 0.0;   // rank sum of the positive differences x - y
  double w_minus = 0.0;  // and of the negative ones
  double statistic = 0.0;  // min(w_plus, w_minus)
  double z = 0.0;        // (w_plus - n(n+1)/4) / sd: negative when x tends to be lower
  double p_value = 1.0;  // two-sided
};
// Paired Wilcoxon signed-rank test of x - y: zero differences dropped (Wilcoxon's
// method), normal approximation with the tie correction, no continuity correction
// (scipy.stats.wilcoxon(x, y, method="approx")). Needs at least one nonzero difference.
SignedRank wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y);

// Holm's step-down adjustment of a family of p-values, in their given order.
std::vector<double> holm(std::span<const double> p);

struct Friedman {
  double statistic = 0.0;  // chi-square, with the tie correction
  double p_value = 1.0;
  std::vector<double> mean_ranks;  // per treatment; rank 1 = lowest value
};
// Friedman's test; blocks[b][t] is treatment t's value in block b (at least 2
// treatments and 2 blocks) (scipy.stats.friedmanchisquare).
Friedman friedman(const std::vector<std::vector<double>>& blocks);

// The quantile of the studentized range of k means at infinite degrees of freedom
// (scipy.stats.studentized_range.ppf(p, k, inf)).
double studentized_range_quantile(double p, int k);
// Nemenyi's critical difference of mean ranks for k treatments over `blocks` blocks.
double nemenyi_critical_difference(int k, std::size_t blocks, double alpha = 0.05);

// Vargha and Delaney's A: P(X > Y) + P(X = Y) / 2 for x and y independent samples
// (scipy.stats.mannwhitneyu(x, y).statistic / (len(x) len(y))).
double vargha_delaney_a(std::span<const double> x, std::span<const double> y);

struct Page {
  double statistic = 0.0;  // L
  double z = 0.0;
  double p_value = 1.0;    // one-sided, for values increasing with the column
};
// Page's trend test; blocks[b][t], columns in their predicted increasing order
// (scipy.stats.page_trend_test(blocks, method="asymptotic")).
Page page_trend(const std::vector<std::vector<double>>& blocks);

struct Spearman {
  double rho = 0.0;
  double p_value = 1.0;  // two-sided, from Student's t with n - 2 degrees of freedom
};
// scipy.stats.spearmanr(x, y). Needs n >= 3 and neither sample constant.
Spearman spearman(std::span<const double> x, std::span<const double> y);

struct Interval {
  double estimate = 0.0;  // the sample mean
  double lo = 0.0;
  double hi = 0.0;
};
// The mean with a percentile-bootstrap interval at `level` (0.95: the 2.5% and 97.5%
// quantiles of `resamples` resampled means, linearly interpolated). Deterministic for a
// seed. A single value gives the point as its interval.
Interval bootstrap_mean(std::span<const double> x, double level = 0.95, std::size_t resamples = 2000,
                        std::uint64_t seed = 1);

// The median (the mean of the two middle values for an even count); x not empty.
double median(std::span<const double> x);
// The q-quantile of ascending `sorted`, linearly interpolated between order statistics
// at position q (n - 1) (numpy.quantile's default).
double quantile_sorted(std::span<const double> sorted, double q);

// The cluster bootstrap's resampling (protocol §7.2): resample b's i-th index among n
// units, floor(u n) with u = (mix(seed + (b n + i + 1) 0x9E3779B97F4A7C15) >> 11) 2^-53,
// a pure function of its arguments (mix: the SplitMix64 finalizer), so that an
// interval can be recomputed elsewhere (tests/fixtures/make_verdict_fixtures.py).
std::size_t resample_index(std::uint64_t seed, std::size_t b, std::size_t i, std::size_t n);

// The one-sided p-values of the signed-rank test of d against 0 (zero values dropped,
// normal approximation, tie correction, no continuity correction): that d tends to be
// below 0 (scipy.stats.wilcoxon(d, alternative="less", method="approx")) or above it.
// 1 when every value is 0.
double signed_rank_p_below(std::span<const double> d);
double signed_rank_p_above(std::span<const double> d);

struct SurvivalStep {
  double time = 0.0;
  double survival = 1.0;  // S(time), just after the events at `time`
  std::size_t at_risk = 0;
  std::size_t events = 0;
};
// The Kaplan-Meier estimate from times and whether each was observed (1) or censored
// (0) there: one step per distinct observed time, in increasing order.
std::vector<SurvivalStep> kaplan_meier(std::span<const double> times, std::span<const std::uint8_t> observed);

// A mean with its normal-approximation 95% band: mean +- 1.96 standard errors.
struct BandPoint {
  double mean = 0.0;
  double lo = 0.0;
  double hi = 0.0;
};
// The mean of n > 0 values from their sum and sum of squares, with its band (the sample
// standard deviation, n - 1 in the denominator; no band for a single value).
BandPoint mean_interval(double sum, double squares, double n);
// What a curve counts at the times after it ended: 0 (a run whose goals were all
// captured has UTD 0 from then on) or its last value (time spent no longer grows).
enum class AfterEnd { zero, last };
// Per t = 0 .. the longest curve's last, the mean over the curves (of unequal length)
// with its band, each ended curve counting `after_end`; empty for no curves.
std::vector<BandPoint> mean_band(const std::vector<const std::vector<double>*>& curves, AfterEnd after_end);

}  // namespace swarmbench::stats
