// The verdict method's pieces (analysis/verdicts.hpp) on numbers whose answers are known.
#include "analysis/verdicts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/random.hpp"

namespace swarmbench {
namespace {

TEST(Verdicts, UnitsJoinItemsThatShareASeedTransitively) {
  // 0-1 share 7, 1-2 share 9, 3 is alone, 4 shares 3 with nobody else.
  const auto units = units_of({{7}, {7, 9}, {9}, {5}, {3}});
  ASSERT_EQ(units.size(), 3U);
  EXPECT_EQ(units[0], (std::vector<std::size_t>{4}));        // smallest seed 3 first
  EXPECT_EQ(units[1], (std::vector<std::size_t>{3}));        // then 5
  EXPECT_EQ(units[2], (std::vector<std::size_t>{0, 1, 2}));  // then 7, items in order
}

TEST(Verdicts, ResampleIndicesAreInRangeDeterministicAndUniform) {
  std::vector<int> count(10, 0);
  for (std::size_t b = 0; b < 2000; ++b) {
    for (std::size_t i = 0; i < 10; ++i) {
      const std::size_t k = stats::resample_index(1, b, i, 10);
      ASSERT_LT(k, 10U);
      ++count[k];
    }
  }
  for (const int c : count) EXPECT_NEAR(c, 2000, 200);  // 20000 draws: sd about 42
  EXPECT_EQ(stats::resample_index(1, 17, 3, 125), stats::resample_index(1, 17, 3, 125));
}

TEST(Verdicts, LogRatiosHaveTheResolutionOffset) {
  EXPECT_DOUBLE_EQ(log_ratio(9.0, 19.0), std::log(0.5));
  EXPECT_NEAR(log_ratio(6e-13, 7e-13), 0.0, 1e-12);  // rounding noise is no effect
  EXPECT_THROW(log_ratio(-1.0, 1.0), std::exception);
}

std::vector<double> shifted_normals(double shift, double sd, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> d(n);
  for (double& x : d) x = shift + sd * rng.normal();
  return d;
}

TEST(Verdicts, APairedEffectBeyondTheMarginIsSupportedAndItsIntervalCoversTheTruth) {
  // d ~ N(ln 0.9, 0.05): the median ratio 0.9. Over 40 seeds the 95% interval covers it
  // in about 38; the verdict is supported in every one.
  int covered = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    PairedEffect e = paired_effect(shifted_normals(std::log(0.9), 0.05, 60, seed), 60, {});
    e.p_holm = e.p;
    e.tost_holm = e.tost_p;
    EXPECT_EQ(paired_verdict(e, {}), Verdict::supported);
    covered += e.ratio.lo <= 0.9 && 0.9 <= e.ratio.hi ? 1 : 0;
    EXPECT_LE(e.ratio.lo, e.ratio.estimate);
    EXPECT_GE(e.ratio.hi, e.ratio.estimate);
  }
  EXPECT_GE(covered, 34);
}

TEST(Verdicts, EveryZeroIsNegligibleAndNeverSignificant) {
  const std::vector<double> zeros(30, 0.0);
  PairedEffect e = paired_effect(zeros, 30, {});
  EXPECT_EQ(e.p, 1.0);
  EXPECT_LT(e.tost_p, 1e-5);
  e.p_holm = e.p;
  e.tost_holm = e.tost_p;
  EXPECT_EQ(paired_verdict(e, {}), Verdict::negligible);
  EXPECT_EQ(e.ratio.estimate, 1.0);
  EXPECT_EQ(e.lower.estimate, 0.5);  // ties count half
}

TEST(Verdicts, TheVerdictRules) {
  PairedEffect e;
  e.p_holm = 0.01;
  e.tost_holm = 0.5;
  e.z = -3.0;
  e.ratio = {0.95, 0.93, 0.97};
  EXPECT_EQ(paired_verdict(e, {}), Verdict::supported);
  e.ratio = {0.97, 0.95, 0.99};  // significant, but the interval reaches into the margin
  EXPECT_EQ(paired_verdict(e, {}), Verdict::inconclusive);
  e.z = 3.0;
  e.ratio = {1.05, 1.03, 1.07};
  EXPECT_EQ(paired_verdict(e, {}), Verdict::contradicted);
  e.p_holm = 0.2;
  EXPECT_EQ(paired_verdict(e, {}), Verdict::inconclusive);
  e.tost_holm = 0.02;  // below alpha / 2
  EXPECT_EQ(paired_verdict(e, {}), Verdict::negligible);
  e.tost_holm = 0.03;  // above it: one alpha per direction
  EXPECT_EQ(paired_verdict(e, {}), Verdict::inconclusive);
}

TEST(Verdicts, TheMinimalDetectableEffectShrinksWithTheSquareRootOfTheUnits) {
  const PairedEffect small = paired_effect(shifted_normals(0.0, 0.1, 25, 1), 25, {});
  const PairedEffect large = paired_effect(shifted_normals(0.0, 0.1, 100, 1), 100, {});
  EXPECT_NEAR(small.mde_lower, 0.5 + 2.8016 / 10.0, 1e-4);  // (z.975 + z.8) / (2 sqrt 25)
  EXPECT_NEAR(large.mde_lower, 0.5 + 2.8016 / 20.0, 1e-4);
  EXPECT_NEAR(std::log(small.mde_ratio) / std::log(large.mde_ratio), 2.0, 0.4);  // sd estimates differ a little
  // Power as stated: an effect at the minimal detectable ratio is significant in about
  // 80% of samples (normal data, 100 units; 200 samples, so 0.68..0.92 is generous).
  int significant = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    significant += paired_effect(shifted_normals(std::log(large.mde_ratio), 0.1, 100, seed + 10), 100, {}).p < 0.05;
  }
  EXPECT_GE(significant, 136);
  EXPECT_LE(significant, 184);
}

TEST(Verdicts, TrendRhoIsWithinBlockAndZeroForAConstantBlock) {
  EXPECT_DOUBLE_EQ(trend_rho(std::vector<double>{1, 2, 3, 4}), 1.0);
  EXPECT_DOUBLE_EQ(trend_rho(std::vector<double>{4, 3, 2, 1}), -1.0);
  EXPECT_EQ(trend_rho(std::vector<double>{150, 150, 150}), 0.0);  // every t50 censored at H
}

}  // namespace
}  // namespace swarmbench
