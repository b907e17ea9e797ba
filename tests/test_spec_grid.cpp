#include "experiments/spec_grid.hpp"

#include <limits>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace swarmbench::spec_detail {
namespace {

Axis axis(const std::string& key, std::vector<double> values) {
  Axis a;
  a.key = key;
  a.field = "world." + key;
  for (const double v : values) a.values.push_back({v, "", false});
  return a;
}

// The point as "key=value ..." in the order the grid gives it.
std::string text_of(const Assignment& a) {
  std::string s;
  for (const auto& [ax, v] : a) s += (s.empty() ? "" : " ") + ax->key + "=" + v->str();
  return s;
}

TEST(SpecGrid, NoAxesIsOnePointOfNothing) {
  const Grid g;
  EXPECT_EQ(g.size(), 1U);
  EXPECT_TRUE(g.point(0).empty());
  const Grid h({}, {});
  EXPECT_EQ(h.size(), 1U);
}

TEST(SpecGrid, TheFirstAxisVariesSlowest) {
  const Grid g({axis("a", {1, 2}), axis("b", {10, 20, 30})}, {});
  ASSERT_EQ(g.size(), 6U);
  const std::vector<std::string> expected{"a=1 b=10", "a=1 b=20", "a=1 b=30", "a=2 b=10", "a=2 b=20", "a=2 b=30"};
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(text_of(g.point(i)), expected[i]) << i;
}

TEST(SpecGrid, MixedRadixDecodesEveryPointOnce) {
  const Grid g({axis("a", {1, 2, 3}), axis("b", {1, 2}), axis("c", {1, 2, 3, 4, 5})}, {});
  ASSERT_EQ(g.size(), 30U);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Assignment p = g.point(i);
    // i = ((a * 2) + b) * 5 + c, digits from 0.
    const auto digit = [&p](std::size_t k) { return static_cast<std::size_t>(p[k].second->number) - 1; };
    EXPECT_EQ((digit(0) * 2 + digit(1)) * 5 + digit(2), i);
    seen.insert(text_of(p));
  }
  EXPECT_EQ(seen.size(), 30U);
}

TEST(SpecGrid, AZipGroupVariesInStepAndCountsAsOneAxis) {
  // b and d zipped: b's place, d pulled up after it, c after both.
  const Grid g({axis("a", {1, 2}), axis("b", {10, 20, 30}), axis("c", {7, 8}), axis("d", {100, 200, 300})},
               {{"b", "d"}});
  ASSERT_EQ(g.size(), 12U);
  EXPECT_EQ(text_of(g.point(0)), "a=1 b=10 d=100 c=7");
  EXPECT_EQ(text_of(g.point(1)), "a=1 b=10 d=100 c=8");
  EXPECT_EQ(text_of(g.point(2)), "a=1 b=20 d=200 c=7");
  EXPECT_EQ(text_of(g.point(11)), "a=2 b=30 d=300 c=8");
  ASSERT_EQ(g.axes().size(), 4U);
  EXPECT_EQ(g.axes()[3].key, "d");  // the axes themselves keep the spec's order
}

TEST(SpecGrid, ASingleValueAxisIsInEveryPoint) {
  const Grid g({axis("a", {5}), axis("b", {1, 2})}, {});
  ASSERT_EQ(g.size(), 2U);
  EXPECT_EQ(text_of(g.point(1)), "a=5 b=2");
}

TEST(SpecGrid, TheSizeSaturatesInsteadOfWrapping) {
  std::vector<Axis> axes;
  for (int k = 0; k < 45; ++k) axes.push_back(axis(fmt::format("a{}", k), {1, 2, 3}));  // 3^45 > 2^71 points
  const Grid g(std::move(axes), {});
  EXPECT_EQ(g.size(), std::numeric_limits<std::size_t>::max());
}

TEST(SpecGrid, WordsAndNumbersPrintAsTheSpecGivesThem) {
  EXPECT_EQ((Value{0.1, "", false}).str(), "0.1");
  EXPECT_EQ((Value{1e19, "", false}).str(), "1e+19");
  EXPECT_EQ((Value{0.0, "decentralized", true}).str(), "decentralized");
}

}  // namespace
}  // namespace swarmbench::spec_detail
