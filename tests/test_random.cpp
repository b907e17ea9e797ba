#include "core/random.hpp"

#include <array>
#include <cmath>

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
