#include "analysis/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/random.hpp"

namespace swarmbench::stats {
namespace {

void require_finite(std::span<const double> x, const char* what) {
  for (const double v : x) {
    if (!std::isfinite(v)) throw Error(fmt::format("{}: a value is not finite ({})", what, v));
  }
}

void require_blocks(const std::vector<std::vector<double>>& blocks, const char* what) {
  if (blocks.size() < 2 || blocks.front().size() < 2) {
    throw Error(fmt::format("{}: needs at least 2 blocks of at least 2 treatments", what));
  }
  for (const auto& row : blocks) {
    if (row.size() != blocks.front().size()) throw Error(fmt::format("{}: blocks of different sizes", what));
    require_finite(row, what);
  }
}

// Sum over groups of tied values of t^3 - t.
double tie_sum(std::span<const double> x) {
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const auto t = static_cast<double>(j - i);
    sum += t * t * t - t;
    i = j;
  }
  return sum;
}

double upper_normal(double z) { return boost::math::cdf(boost::math::complement(boost::math::normal(), z)); }

// Column sums of the within-block mid-ranks.
std::vector<double> rank_sums(const std::vector<std::vector<double>>& blocks, double& ties) {
  std::vector<double> sums(blocks.front().size(), 0.0);
  ties = 0.0;
  for (const auto& row : blocks) {
    const std::vector<double> r = mid_ranks(row);
    for (std::size_t t = 0; t < r.size(); ++t) sums[t] += r[t];
    ties += tie_sum(row);
  }
  return sums;
}

}  // namespace

std::vector<double> mid_ranks(std::span<const double> x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> ranks(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && x[order[j]] == x[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = rank;
    i = j;
  }
  return ranks;
}

SignedRank wilcoxon_signed_rank(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw Error("wilcoxon: samples of different sizes");
  require_finite(x, "wilcoxon");
  require_finite(y, "wilcoxon");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] != y[i]) d.push_back(x[i] - y[i]);
  }
  if (d.empty()) throw Error("wilcoxon: every difference is zero");
  std::vector<double> magnitude(d.size());
  std::transform(d.begin(), d.end(), magnitude.begin(), [](double v) { return std::abs(v); });
  const std::vector<double> r = mid_ranks(magnitude);
  SignedRank out;
  out.n = d.size();
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0.0 ? out.w_plus : out.w_minus) += r[i];
  out.statistic = std::min(out.w_plus, out.w_minus);
  const auto n = static_cast<double>(out.n);
  const double mean = n * (n + 1.0) / 4.0;
  const double variance = (n * (n + 1.0) * (2.0 * n + 1.0) - 0.5 * tie_sum(r)) / 24.0;
  out.z = variance > 0.0 ? (out.w_plus - mean) / std::sqrt(variance) : 0.0;
  out.p_value = std::min(1.0, 2.0 * upper_normal(std::abs(out.z)));
  return out;
}

std::vector<double> holm(std::span<const double> p) {
  require_finite(p, "holm");
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size());
  double running = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(p.size() - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

Friedman friedman(const std::vector<std::vector<double>>& blocks) {
  require_blocks(blocks, "friedman");
  const auto n = static_cast<double>(blocks.size());
  const auto k = static_cast<double>(blocks.front().size());
  double ties = 0.0;
  const std::vector<double> sums = rank_sums(blocks, ties);
  double squares = 0.0;
  for (const double s : sums) squares += s * s;
  const double c = 1.0 - ties / (k * (k * k - 1.0) * n);
  Friedman out;
  out.statistic = c > 0.0 ? (12.0 / (k * n * (k + 1.0)) * squares - 3.0 * n * (k + 1.0)) / c : 0.0;
  out.p_value = boost::math::cdf(boost::math::complement(boost::math::chi_squared(k - 1.0), std::max(0.0, out.statistic)));
  for (const double s : sums) out.mean_ranks.push_back(s / n);
  return out;
}

double studentized_range_quantile(double p, int k) {
  if (!(p > 0.0 && p < 1.0) || k < 2) throw Error("studentized_range_quantile: needs 0 < p < 1 and k >= 2");
  const boost::math::normal normal;
  // P(range of k standard normals <= q) = k * integral phi(z) [Phi(z) - Phi(z - q)]^(k-1) dz.
  auto cdf = [&](double q) {
    auto f = [&](double z) {
      return boost::math::pdf(normal, z) * std::pow(boost::math::cdf(normal, z) - boost::math::cdf(normal, z - q), k - 1);
    };
    // phi(z) < 1e-17 beyond |z| = 9, far below the accuracy asked.
    return k * boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, -9.0, 9.0 + q, 10, 1e-12);
  };
  boost::math::tools::eps_tolerance<double> tolerance(40);
  std::uintmax_t iterations = 200;
  const auto [lo, hi] =
      boost::math::tools::toms748_solve([&](double q) { return cdf(q) - p; }, 1e-6, 40.0, tolerance, iterations);
  return 0.5 * (lo + hi);
}

double nemenyi_critical_difference(int k, std::size_t blocks, double alpha) {
  if (blocks == 0) throw Error("nemenyi: no blocks");
  const double q = studentized_range_quantile(1.0 - alpha, k) / std::sqrt(2.0);
  return q * std::sqrt(k * (k + 1.0) / (6.0 * static_cast<double>(blocks)));
}

double vargha_delaney_a(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty()) throw Error("vargha_delaney_a: an empty sample");
  require_finite(x, "vargha_delaney_a");
  require_finite(y, "vargha_delaney_a");
  std::vector<double> both(x.begin(), x.end());
  both.insert(both.end(), y.begin(), y.end());
  const std::vector<double> r = mid_ranks(both);
  const double rx = std::accumulate(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(x.size()), 0.0);
  const auto m = static_cast<double>(x.size());
  const auto n = static_cast<double>(y.size());
  return (rx - m * (m + 1.0) / 2.0) / (m * n);
}

Page page_trend(const std::vector<std::vector<double>>& blocks) {
  require_blocks(blocks, "page_trend");
  const auto m = static_cast<double>(blocks.size());
  const auto n = static_cast<double>(blocks.front().size());
  double ties = 0.0;
  const std::vector<double> sums = rank_sums(blocks, ties);
  Page out;
  for (std::size_t t = 0; t < sums.size(); ++t) out.statistic += static_cast<double>(t + 1) * sums[t];
  const double mean = m * n * (n + 1.0) * (n + 1.0) / 4.0;
  const double variance = m * n * n * (n + 1.0) * (n * n - 1.0) / 144.0;
  out.z = (out.statistic - mean) / std::sqrt(variance);
  out.p_value = upper_normal(out.z);
  return out;
}

Spearman spearman(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size() || x.size() < 3) throw Error("spearman: needs two samples of the same size, at least 3");
  require_finite(x, "spearman");
  require_finite(y, "spearman");
  const std::vector<double> rx = mid_ranks(x);
  const std::vector<double> ry = mid_ranks(y);
  const auto n = static_cast<double>(x.size());
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / n;
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / n;
  double sxy = 0.0;
  double sxx = 0.0;
  double syy = 0.0;
  for (std::size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  if (sxx == 0.0 || syy == 0.0) throw Error("spearman: a sample is constant");
  Spearman out;
  out.rho = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  const double dof = n - 2.0;
  if (std::abs(out.rho) == 1.0) {
    out.p_value = 0.0;
    return out;
  }
  const double t = out.rho * std::sqrt(dof / ((out.rho + 1.0) * (1.0 - out.rho)));
  out.p_value = 2.0 * boost::math::cdf(boost::math::complement(boost::math::students_t(dof), std::abs(t)));
  return out;
}

Interval bootstrap_mean(std::span<const double> x, double level, std::size_t resamples, std::uint64_t seed) {
  if (x.empty()) throw Error("bootstrap_mean: an empty sample");
  if (!(level > 0.0 && level < 1.0) || resamples < 2) {
    throw Error("bootstrap_mean: needs 0 < level < 1 and at least 2 resamples");
  }
  require_finite(x, "bootstrap_mean");
  const auto n = static_cast<double>(x.size());
  Interval out;
  out.estimate = std::accumulate(x.begin(), x.end(), 0.0) / n;
  if (x.size() == 1) {
    out.lo = out.hi = out.estimate;
    return out;
  }
  Rng rng(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += x[rng.below(x.size())];
    m = sum / n;
  }
  std::sort(means.begin(), means.end());
  out.lo = quantile_sorted(means, 0.5 * (1.0 - level));
  out.hi = quantile_sorted(means, 0.5 * (1.0 + level));
  return out;
}

double median(std::span<const double> x) {
  if (x.empty()) throw Error("median: an empty sample");
  std::vector<double> v(x.begin(), x.end());
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

double quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) throw Error("quantile: an empty sample");
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

std::size_t resample_index(std::uint64_t seed, std::size_t b, std::size_t i, std::size_t n) {
  std::uint64_t z = seed + (static_cast<std::uint64_t>(b) * n + i + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  z ^= z >> 31U;
  const double u = static_cast<double>(z >> 11U) * 0x1.0p-53;
  return std::min(static_cast<std::size_t>(u * static_cast<double>(n)), n - 1);
}

double signed_rank_p_below(std::span<const double> d) {
  if (std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; })) return 1.0;
  const std::vector<double> zero(d.size(), 0.0);
  return boost::math::cdf(boost::math::normal(), wilcoxon_signed_rank(d, zero).z);
}

double signed_rank_p_above(std::span<const double> d) {
  if (std::all_of(d.begin(), d.end(), [](double v) { return v == 0.0; })) return 1.0;
  const std::vector<double> zero(d.size(), 0.0);
  return upper_normal(wilcoxon_signed_rank(d, zero).z);
}

std::vector<SurvivalStep> kaplan_meier(std::span<const double> times, std::span<const std::uint8_t> observed) {
  if (times.size() != observed.size()) throw Error("kaplan_meier: times and flags of different sizes");
  require_finite(times, "kaplan_meier");
  std::vector<std::size_t> order(times.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
  std::vector<SurvivalStep> steps;
  double survival = 1.0;
  std::size_t at_risk = times.size();
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    std::size_t events = 0;
    while (j < order.size() && times[order[j]] == times[order[i]]) events += observed[order[j++]] != 0 ? 1 : 0;
    if (events > 0) {
      survival *= 1.0 - static_cast<double>(events) / static_cast<double>(at_risk);
      steps.push_back({times[order[i]], survival, at_risk, events});
    }
    at_risk -= j - i;  // the censored at a time are at risk at it, as usual
    i = j;
  }
  return steps;
}

std::vector<BandPoint> mean_band(const std::vector<const std::vector<double>*>& curves, AfterEnd after_end) {
  std::size_t length = 0;
  for (const auto* c : curves) length = std::max(length, c->size());
  std::vector<BandPoint> out(length);
  const auto n = static_cast<double>(curves.size());
  for (std::size_t t = 0; t < length && n > 0; ++t) {
    double sum = 0.0;
    double squares = 0.0;
    for (const auto* c : curves) {
      const double x = t < c->size() ? (*c)[t] : after_end == AfterEnd::zero || c->empty() ? 0.0 : c->back();
      sum += x;
      squares += x * x;
    }
    out[t] = mean_interval(sum, squares, n);
  }
  return out;
}

BandPoint mean_interval(double sum, double squares, double n) {
  const double mean = sum / n;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (squares - n * mean * mean) / (n - 1))) : 0.0;
  const double half = 1.96 * sd / std::sqrt(n);
  return {mean, mean - half, mean + half};
}

}  // namespace swarmbench::stats
