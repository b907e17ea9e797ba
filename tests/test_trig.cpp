// core/trig: headings into unit vectors at each numerics version. v1 is libm's cos and
// sin to the bit; v2 (SLEEF) stays within its stated 3.5 ulp of the exact values
// (long double's sincosl as the yardstick, whose own error is about 2^-11 of a double's
// ulp), gives the same bits from either lane and for any count, and p + v (cos, sin)
// matches step_along.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.hpp"
#include "core/trig.hpp"

namespace swarmbench {
namespace {

// |got - exact| in units of the last place of the exact value (at least the smallest
// normal's, so values near 0 are held to an absolute bound).
double ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::max(std::nextafter(std::abs(e), std::numeric_limits<double>::infinity()) - std::abs(e),
                              std::numeric_limits<double>::min());
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / ulp);
}

std::vector<double> angles(int n) {
  // Headings the step problem makes: a bearing in [-pi, pi] plus an offset in [-pi, pi].
  Rng rng(26);
  std::vector<double> a(static_cast<std::size_t>(n));
  for (double& x : a) x = rng.uniform(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
  a[0] = 0.0;
  a[1] = std::numbers::pi;
  a[2] = -std::numbers::pi / 2;
  a[3] = 1e-300;
  return a;
}

TEST(Trig, V1IsLibmToTheBit) {
  const std::vector<double> a = angles(10001);
  std::vector<double> c(a.size());
  std::vector<double> s(a.size());
  sincos_n(a.data(), a.size(), c.data(), s.data(), Numerics::v1);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(c[k], std::cos(a[k])) << a[k];
    ASSERT_EQ(s[k], std::sin(a[k])) << a[k];
  }
}

TEST(Trig, V2IsWithinItsStatedUlpBound) {
  const std::vector<double> a = angles(400001);
  std::vector<double> c(a.size());
  std::vector<double> s(a.size());
  sincos_n(a.data(), a.size(), c.data(), s.data(), Numerics::v2);
  double worst = 0.0;
  double differs = 0.0;  // share of values not equal to libm's: v2 is a different sine
  for (std::size_t k = 0; k < a.size(); ++k) {
    const long double x = a[k];
    worst = std::max({worst, ulps(c[k], std::cos(x)), ulps(s[k], std::sin(x))});
    differs += (c[k] != std::cos(a[k]) || s[k] != std::sin(a[k])) ? 1.0 : 0.0;
  }
  EXPECT_LE(worst, 3.5);
  EXPECT_GT(differs / static_cast<double>(a.size()), 0.01) << "v2 should not be libm under another name";
  std::printf("v2: worst %.3f ulp over %zu angles; %.1f%% differ from libm\n", worst, a.size(),
              100.0 * differs / static_cast<double>(a.size()));
}

TEST(Trig, V2GivesTheSameBitsFromEitherLaneAndAnyCount) {
  const std::vector<double> a = angles(1001);  // odd: the last angle goes alone
  std::vector<double> c(a.size());
  std::vector<double> s(a.size());
  sincos_n(a.data(), a.size(), c.data(), s.data(), Numerics::v2);
  for (std::size_t k = 0; k < a.size(); ++k) {
    double c1 = 0.0;
    double s1 = 0.0;
    sincos_n(&a[k], 1, &c1, &s1, Numerics::v2);
    ASSERT_EQ(c1, c[k]);
    ASSERT_EQ(s1, s[k]);
    const Vec2 p(3.0, -4.0);
    ASSERT_EQ(step_along(p, a[k], 5.0, Numerics::v2), Vec2(p + 5.0 * Vec2(c1, s1)));
    ASSERT_EQ(step_along(p, a[k], 5.0, Numerics::v1), step_along(p, a[k], 5.0));
  }
}

}  // namespace
}  // namespace swarmbench
