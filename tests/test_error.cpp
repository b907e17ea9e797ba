#include "core/error.hpp"

#include <type_traits>

#include <gtest/gtest.h>

#include "algorithms/params.hpp"
#include "algorithms/registry.hpp"

namespace swarmbench {
namespace {

// What `f` throws, as an Error.
template <class F>
Error thrown_by(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error";
  return Error("none");
}

TEST(Error, ABadValueIsItsPartsAndTheMessageFollowsThem) {
  static_assert(std::is_nothrow_copy_constructible_v<Error>);
  const Error e(BadValue{"world.robots", "0", "[1, 1000]", "{value} is out of range; allowed {allowed}"});
  EXPECT_STREQ(e.what(), "world.robots: 0 is out of range; allowed [1, 1000]");
  EXPECT_EQ(e.field(), "world.robots");
  EXPECT_EQ(e.value(), "0");
  EXPECT_EQ(e.allowed(), "[1, 1000]");
  EXPECT_EQ(e.problem(), "0 is out of range; allowed [1, 1000]");
  // Placed, renamed and given another value, it keeps its parts.
  const Error placed = e.with_field("robots").with_value("1e+19").at("spec t.toml:4:10");
  EXPECT_STREQ(placed.what(), "spec t.toml:4:10: robots: 1e+19 is out of range; allowed [1, 1000]");
  EXPECT_EQ(placed.field(), "robots");
  EXPECT_EQ(placed.value(), "1e+19");
  EXPECT_EQ(placed.allowed(), "[1, 1000]");
  EXPECT_STREQ(placed.at("outer").what(), "outer: spec t.toml:4:10: robots: 1e+19 is out of range; allowed [1, 1000]");
  EXPECT_STREQ(placed.with_field("world.robots").what(),
               "spec t.toml:4:10: world.robots: 1e+19 is out of range; allowed [1, 1000]");
}

TEST(Error, BracesOfTheWordingAreLiteralOnlyWhenDoubled) {
  const Error e(BadValue{"f", "{allowed}", "[0, 1]", literal_text("{x} ") + "'{value}' {oops} {allowed}"});
  // A value is never read as wording, whatever it holds.
  EXPECT_STREQ(e.what(), "f: {x} '{allowed}' {oops} [0, 1]");
}

TEST(Error, AMessageAloneHasNoParts) {
  const Error e("cannot read x.toml");
  EXPECT_EQ(e.bad_value(), nullptr);
  EXPECT_EQ(e.field(), "");
  EXPECT_EQ(e.value(), "");
  EXPECT_EQ(e.problem(), "cannot read x.toml");
  EXPECT_STREQ(e.at("spec").what(), "spec: cannot read x.toml");
  EXPECT_STREQ(e.with_field("g").with_value("1").what(), "cannot read x.toml");
}

TEST(Error, TheRequireHelpersFillTheParts) {
  const Error e = thrown_by([] { require_in_range("world.horizon", -1, 1, 1'000'000); });
  EXPECT_STREQ(e.what(), "world.horizon: -1 is out of range; allowed [1, 1000000]");
  EXPECT_EQ(e.field(), "world.horizon");
  EXPECT_EQ(e.value(), "-1");
  EXPECT_EQ(e.allowed(), "[1, 1000000]");
  const Error open = thrown_by([] { require_in_open_closed("world.width", 0, 0, 1e6); });
  EXPECT_EQ(open.allowed(), "(0, 1000000]");
}

TEST(Error, ParameterValidationFillsTheParts) {
  const Error range = thrown_by([] { check_algorithm("hbmo-tabu", {{"alpha", 1.5}}, 80); });
  EXPECT_STREQ(range.what(), "hbmo-tabu.alpha: 1.5 is out of range; allowed (0, 1)");
  EXPECT_EQ(range.field(), "hbmo-tabu.alpha");
  EXPECT_EQ(range.value(), "1.5");
  EXPECT_EQ(range.allowed(), "(0, 1)");
  const Error integer = thrown_by([] { check_algorithm("aco", {{"archive", 2.5}}, 80); });
  EXPECT_EQ(integer.field(), "aco.archive");
  EXPECT_EQ(integer.allowed(), "[2, 10000], integer");
  // An unknown name: the field is the algorithm it was looked up in, the value the name.
  const Error unknown = thrown_by([] { check_algorithm("hbmo-tabu", {{"alpah", 0.5}}, 80); });
  EXPECT_EQ(std::string(unknown.what()).rfind("hbmo-tabu: unknown parameter 'alpah'; did you mean 'alpha'? parameters: ", 0),
            0U)
      << unknown.what();
  EXPECT_EQ(unknown.field(), "hbmo-tabu");
  EXPECT_EQ(unknown.value(), "alpah");
  EXPECT_NE(unknown.allowed().find("alpha"), std::string::npos);
  const Error none = thrown_by([] { check_algorithm("greedy", {{"alpha", 0.5}}, 80); });
  EXPECT_STREQ(none.what(), "greedy: unknown parameter 'alpha'; greedy has no parameters");
  const Error word = thrown_by([] { param_value("hbmo-tabu", "alpha", "fast"); });
  EXPECT_STREQ(word.what(), "hbmo-tabu.alpha: 'fast' is not a number; allowed (0, 1)");
  EXPECT_EQ(word.value(), "fast");
  const Error budget = thrown_by([] { check_algorithm("hbmo-tabu", {{"spermatheca", 70}}, 80); });
  EXPECT_EQ(budget.field(), "hbmo-tabu.spermatheca");
  EXPECT_EQ(budget.value(), "70");
}

}  // namespace
}  // namespace swarmbench
