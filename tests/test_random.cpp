#include "core/random.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace swarmbench {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  Rng c(43);
  Rng d(42);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += c.next_u64() == d.next_u64() ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(Rng, UniformMomentsOverManyDraws) {
  Rng rng(7);
  constexpr int n = 200000;
  double sum = 0;
  double sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  // Standard error of the mean is 0.29 / sqrt(n) = 6.5e-4: 8 sigma margins.
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 0.003);
}

TEST(Rng, NormalMomentsOverManyDraws) {
  Rng rng(8);
  constexpr int n = 200000;
  double sum = 0;
  double sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sum2 / n, 1.0, 0.03);
}

// Both samplers over a million draws: the four moments, and the mass beyond 1, 2, 3 and
// 3.9 standard deviations (3.9 is past the ziggurat's base strip, 3.71, so its tail
// sampler is exercised), each within 6 standard errors.
class NormalSampler : public ::testing::TestWithParam<Numerics> {};

TEST_P(NormalSampler, MatchesTheStandardNormal) {
  Rng rng(26, GetParam());
  constexpr int n = 1000000;
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  std::array<double, 4> cut{1.0, 2.0, 3.0, 3.9};
  std::array<int, 4> beyond{};
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    m1 += z;
    m2 += z * z;
    m3 += z * z * z;
    m4 += z * z * z * z;
    for (std::size_t c = 0; c < cut.size(); ++c) beyond[c] += std::abs(z) > cut[c] ? 1 : 0;
  }
  // Standard errors at n = 1e6: mean 0.001, E z^2 0.0014, E z^3 0.0039, E z^4 0.0097.
  EXPECT_NEAR(m1 / n, 0.0, 0.006);
  EXPECT_NEAR(m2 / n, 1.0, 0.009);
  EXPECT_NEAR(m3 / n, 0.0, 0.024);
  EXPECT_NEAR(m4 / n, 3.0, 0.06);
  for (std::size_t c = 0; c < cut.size(); ++c) {
    const double p = std::erfc(cut[c] / std::sqrt(2.0));
    const double se = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(beyond[c]) / n, p, 6 * se) << "beyond " << cut[c];
  }
}

INSTANTIATE_TEST_SUITE_P(Numerics, NormalSampler, ::testing::Values(Numerics::v1, Numerics::v2),
                         [](const auto& tested) { return "v" + std::to_string(static_cast<int>(tested.param)); });

// v1 is Box–Muller on the engine's uniforms, as every result before numerics 2 was
// drawn; the uniforms themselves do not depend on the numerics.
TEST(Rng, V1NormalIsBoxMullerAndUniformsAreShared) {
  Rng v1(5, Numerics::v1);
  Rng v2(5, Numerics::v2);
  Rng u(5);
  const double u1 = 1.0 - u.uniform();
  const double u2 = u.uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  EXPECT_EQ(v1.normal(), r * std::cos(2.0 * std::numbers::pi * u2));
  EXPECT_EQ(v1.normal(), r * std::sin(2.0 * std::numbers::pi * u2));
  Rng a(6, Numerics::v1);
  Rng b(6, Numerics::v2);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform(), b.uniform());
  EXPECT_NE(v2.normal(), Rng(5, Numerics::v1).normal());
  EXPECT_EQ(v2.numerics(), Numerics::v2);
}

TEST(Rng, BelowIsUniformOverItsRange) {
  Rng rng(9);
  std::array<int, 6> counts{};
  constexpr int n = 60000;
  for (int i = 0; i < n; ++i) {
    const auto k = rng.below(6);
    ASSERT_LT(k, 6U);
    ++counts[k];
  }
  for (const int c : counts) EXPECT_NEAR(c, n / 6, 500);  // sd ~ 91
}

TEST(Seeds, DerivedSeedsArePureAndDistinct) {
  EXPECT_EQ(world_seed(1, 7, 2), world_seed(1, 7, 2));
  EXPECT_NE(world_seed(1, 7, 2), world_seed(1, 7, 3));
  EXPECT_NE(world_seed(1, 7, 2), world_seed(1, 2, 7));
  EXPECT_NE(world_seed(1, 7, 2), world_seed(2, 7, 2));
  EXPECT_NE(optimizer_seed(1, 7, 2, "pso"), optimizer_seed(1, 7, 2, "aco"));
  EXPECT_NE(optimizer_seed(1, 7, 2, "pso"), world_seed(1, 7, 2));
}

TEST(Seeds, FormatIsStableAcrossBuilds) {
  // Pinned: changing the derivation silently changes every stored world.
  EXPECT_EQ(world_seed(1, 7, 2), 0x8092976d3c4a8ddbULL);
  EXPECT_EQ(hash_name("greedy"), hash_name("greedy"));
  EXPECT_EQ(hash_name(""), 0xcbf29ce484222325ULL);  // FNV-1a offset basis
}

}  // namespace
}  // namespace swarmbench
