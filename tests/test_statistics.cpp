// analysis/statistics against SciPy: tests/fixtures/statistics.toml holds inputs and
// SciPy's answers (made by tests/fixtures/make_statistics_fixtures.py); every value must
// agree to 1e-6 relative. Then the cases SciPy's files do not cover.
#include "analysis/statistics.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/random.hpp"
#include "scenarios/toml_text.hpp"

namespace swarmbench::stats {
namespace {

const toml::table& fixtures() {
  static const toml::table t = [] {
    const std::string path = std::string(SWARMBENCH_SOURCE_DIR) + "/tests/fixtures/statistics.toml";
    return parse_toml(read_text_file(path, "fixture"), "fixture", path);
  }();
  return t;
}

std::vector<double> numbers(const toml::table& t, const char* key) {
  std::vector<double> out;
  for (const auto& v : *t[key].as_array()) out.push_back(v.value<double>().value());
  return out;
}
double number(const toml::table& t, const char* key) { return t[key].value<double>().value(); }

std::vector<std::vector<double>> blocks(const toml::table& t) {
  const std::vector<double> flat = numbers(t, "values");
  const auto k = static_cast<std::size_t>(t["treatments"].value<int>().value());
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < flat.size(); i += k) out.emplace_back(flat.begin() + i, flat.begin() + i + k);
  return out;
}

// Each fixture table of `name`, with a count so that an empty file cannot pass.
template <typename Check>
void for_each_case(const char* name, std::size_t at_least, Check check) {
  const toml::array* cases = fixtures()[name].as_array();
  ASSERT_NE(cases, nullptr) << name;
  ASSERT_GE(cases->size(), at_least) << name;
  for (const auto& c : *cases) check(*c.as_table());
}

void expect_close(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 1e-6 * std::max(std::abs(want), 1e-300)) << what;
}

TEST(Statistics, WilcoxonMatchesSciPy) {
  for_each_case("wilcoxon", 4, [](const toml::table& c) {
    const SignedRank r = wilcoxon_signed_rank(numbers(c, "x"), numbers(c, "y"));
    expect_close(r.statistic, number(c, "statistic"), "statistic");
    expect_close(r.p_value, number(c, "p_value"), "p");
  });
}

TEST(Statistics, FriedmanMatchesSciPy) {
  for_each_case("friedman", 4, [](const toml::table& c) {
    const Friedman r = friedman(blocks(c));
    expect_close(r.statistic, number(c, "statistic"), "statistic");
    expect_close(r.p_value, number(c, "p_value"), "p");
    const std::vector<double> ranks = numbers(c, "mean_ranks");
    ASSERT_EQ(r.mean_ranks.size(), ranks.size());
    for (std::size_t i = 0; i < ranks.size(); ++i) expect_close(r.mean_ranks[i], ranks[i], "mean rank");
  });
}

TEST(Statistics, PageMatchesSciPy) {
  for_each_case("page", 3, [](const toml::table& c) {
    const Page r = page_trend(blocks(c));
    expect_close(r.statistic, number(c, "statistic"), "L");
    expect_close(r.p_value, number(c, "p_value"), "p");
  });
}

TEST(Statistics, SpearmanMatchesSciPy) {
  for_each_case("spearman", 3, [](const toml::table& c) {
    const Spearman r = spearman(numbers(c, "x"), numbers(c, "y"));
    expect_close(r.rho, number(c, "rho"), "rho");
    expect_close(r.p_value, number(c, "p_value"), "p");
  });
}

TEST(Statistics, VarghaDelaneyMatchesSciPy) {
  for_each_case("vargha_delaney", 3, [](const toml::table& c) {
    expect_close(vargha_delaney_a(numbers(c, "x"), numbers(c, "y")), number(c, "a"), "A");
  });
}

TEST(Statistics, StudentizedRangeMatchesSciPy) {
  for_each_case("studentized_range", 6, [](const toml::table& c) {
    const int k = c["k"].value<int>().value();
    expect_close(studentized_range_quantile(number(c, "p"), k), number(c, "q"), "q");
  });
  // Demsar (2006), Table 5(a), to its three decimals: Nemenyi's q_0.05 = 2.343 for k = 3,
  // 3.164 for k = 10.
  EXPECT_NEAR(studentized_range_quantile(0.95, 3) / std::sqrt(2.0), 2.343, 1e-3);
  EXPECT_NEAR(studentized_range_quantile(0.95, 10) / std::sqrt(2.0), 3.164, 1e-3);
  EXPECT_NEAR(nemenyi_critical_difference(3, 125), 2.343 * std::sqrt(3.0 * 4.0 / (6.0 * 125.0)), 1e-3);
}

TEST(Statistics, HolmAdjustsStepDownAndStaysMonotone) {
  // m = 4: sorted p 0.01, 0.02, 0.03, 0.5 -> 0.04, 0.06, 0.06 (monotone), 0.5.
  const std::vector<double> adjusted = holm(std::vector<double>{0.03, 0.5, 0.01, 0.02});
  ASSERT_EQ(adjusted.size(), 4U);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.04);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.5);
  EXPECT_DOUBLE_EQ(holm(std::vector<double>{0.6, 0.7})[1], 1.0);  // capped at 1
}

TEST(Statistics, MidRanksShareTies) {
  EXPECT_EQ(mid_ranks(std::vector<double>{3.0, 1.0, 3.0, 2.0}), (std::vector<double>{3.5, 1.0, 3.5, 2.0}));
}

TEST(Statistics, WilcoxonSignTellsWhichSampleIsLower) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::vector<double> y = x;
  for (double& v : y) v += 1.5;
  const SignedRank r = wilcoxon_signed_rank(x, y);
  EXPECT_LT(r.z, 0.0);  // x lower
  EXPECT_EQ(r.w_plus, 0.0);
  EXPECT_LT(r.p_value, 0.01);
}

TEST(Statistics, BootstrapIntervalsCoverTheMeanAsOftenAsTheyShould) {
  // 400 samples of 25 from N(10, 3): a 95% percentile interval covers 10 in about 93-95%
  // of them (the percentile method runs a little short at n = 25). Binomial sd 1.2%.
  Rng rng(5);
  int covered = 0;
  double width = 0.0;
  for (int s = 0; s < 400; ++s) {
    std::vector<double> x(25);
    for (double& v : x) v = 10.0 + 3.0 * rng.normal();
    const Interval ci = bootstrap_mean(x, 0.95, 1000, static_cast<std::uint64_t>(s) + 1);
    EXPECT_LE(ci.lo, ci.estimate);
    EXPECT_GE(ci.hi, ci.estimate);
    covered += ci.lo <= 10.0 && 10.0 <= ci.hi ? 1 : 0;
    width += ci.hi - ci.lo;
  }
  EXPECT_GT(covered, 0.89 * 400);
  EXPECT_LT(covered, 0.985 * 400);
  // The normal interval's width is 2 * 1.96 * 3 / 5 = 2.35; the bootstrap's is close.
  EXPECT_NEAR(width / 400.0, 2.35, 0.15);
  // The same seed gives the same interval.
  const std::vector<double> x{1, 5, 2, 8, 3};
  EXPECT_EQ(bootstrap_mean(x, 0.9, 500, 3).lo, bootstrap_mean(x, 0.9, 500, 3).lo);
}

TEST(Statistics, KaplanMeierMatchesTheTextbookExample) {
  // Freireich et al. (1963), 6-MP arm, as in every survival textbook; 0 = censored.
  const std::vector<double> t{6, 6, 6, 6, 7, 9, 10, 10, 11, 13, 16, 17, 19, 20, 22, 23, 25, 32, 32, 34, 35};
  const std::vector<std::uint8_t> seen{1, 1, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0};
  const std::vector<SurvivalStep> km = kaplan_meier(t, seen);
  const std::vector<std::pair<double, double>> want{{6, 0.857}, {7, 0.807}, {10, 0.753}, {13, 0.690},
                                                    {16, 0.627}, {22, 0.538}, {23, 0.448}};
  ASSERT_EQ(km.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(km[i].time, want[i].first);
    EXPECT_NEAR(km[i].survival, want[i].second, 5e-4) << km[i].time;
  }
  EXPECT_EQ(km[0].at_risk, 21U);
  EXPECT_EQ(km[0].events, 3U);
  EXPECT_EQ(km[1].at_risk, 17U);
}

TEST(Statistics, BadInputIsRefusedWithTheTestNamed) {
  EXPECT_THROW(wilcoxon_signed_rank(std::vector<double>{1, 2}, std::vector<double>{1, 2}), Error);
  EXPECT_THROW(wilcoxon_signed_rank(std::vector<double>{1, NAN}, std::vector<double>{2, 3}), Error);
  EXPECT_THROW(spearman(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}), Error);
  EXPECT_THROW(friedman({{1.0, 2.0}}), Error);
  try {
    page_trend({{1.0, 2.0}, {1.0}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("page_trend"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmbench::stats
