#include "algorithms/params.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

std::string error_of(const std::string& algorithm, const ParamValues& p) {
  try {
    check_algorithm(algorithm, p, 80);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Params, DefaultsAndOverrides) {
  const std::vector<ParamSpec> specs{{"a", ParamKind::real, 0.5, Range::open(0, 1), {}, "a"},
                                     {"n", ParamKind::integer, 3, Range::closed(1, 10), {}, "n"}};
  const Params p("algo", specs, {{"n", 7}});
  EXPECT_EQ(p["a"], 0.5);
  EXPECT_EQ(p.integer("n"), 7);
  EXPECT_EQ(specs[0].range_text(), "(0, 1)");
  EXPECT_EQ(specs[1].range_text(), "[1, 10], integer");
}

TEST(Params, UnknownNameSuggestsTheClosest) {
  const std::string e = error_of("hbmo-tabu", {{"alpah", 0.5}});
  EXPECT_NE(e.find("hbmo-tabu: unknown parameter 'alpah'; did you mean 'alpha'?"), std::string::npos) << e;
}

TEST(Params, OutOfRangeNanAndNonIntegerAreRefused) {
  EXPECT_NE(error_of("hbmo-tabu", {{"alpha", 1.5}}).find("hbmo-tabu.alpha: 1.5 is out of range; allowed (0, 1)"),
            std::string::npos);
  EXPECT_NE(error_of("hbmo", {{"gamma", 0.0}}).find("hbmo.gamma"), std::string::npos);
  EXPECT_NE(error_of("pso", {{"chi", std::nan("")}}).find("pso.chi: nan"), std::string::npos);
  EXPECT_NE(error_of("aco", {{"archive", 2.5}}).find("aco.archive: 2.5 is out of range; allowed [2, 10000], integer"),
            std::string::npos);
  EXPECT_NE(error_of("aco", {{"xi", std::numeric_limits<double>::infinity()}}).find("aco.xi"), std::string::npos);
  EXPECT_NE(error_of("greedy", {{"alpha", 0.5}}).find("greedy: unknown parameter 'alpha'"), std::string::npos);
}

TEST(Params, RelatedParametersAreChecked) {
  EXPECT_NE(error_of("hbmo-tabu", {{"speed_min", 0.8}, {"speed_max", 0.6}}).find("hbmo-tabu.speed_max"),
            std::string::npos);
  EXPECT_NE(error_of("hbmo", {{"energy_threshold", 0.6}}).find("hbmo.energy_threshold"), std::string::npos);
  EXPECT_NE(error_of("hbmo", {{"random_drones", 30}}).find("hbmo.random_drones"), std::string::npos);
}

TEST(Params, AssignmentParsing) {
  EXPECT_EQ(split_param_assignment("alpha=0.25"), (std::pair<std::string, std::string>{"alpha", "0.25"}));
  EXPECT_THROW(split_param_assignment("alpha"), Error);
  EXPECT_THROW(split_param_assignment("=1"), Error);
  EXPECT_THROW(split_param_assignment("alpha="), Error);
  EXPECT_EQ(param_value("hbmo-tabu", "alpha", "0.25"), 0.25);
  EXPECT_THROW(param_value("hbmo-tabu", "alpha", "fast"), Error);
  EXPECT_THROW(param_value("hbmo-tabu", "alpha", "1x"), Error);
  EXPECT_THROW(param_value("hbmo-tabu", "alpah", "1"), Error);
}

TEST(Params, EveryAlgorithmDocumentsItsParameters) {
  for (const auto& a : algorithms()) {
    EXPECT_FALSE(a.description.empty()) << a.name;
    for (const auto& p : a.params) {
      EXPECT_FALSE(p.description.empty()) << a.name << "." << p.name;
      EXPECT_TRUE(p.admits(p.default_value)) << a.name << "." << p.name;
    }
  }
}

}  // namespace
}  // namespace swarmbench
