#include "algorithms/registry.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

TEST(Registry, ListsTheBaselinesWithTheirKinds) {
  EXPECT_EQ(find_algorithm("random").kind, AlgorithmKind::searcher);
  EXPECT_EQ(find_algorithm("greedy").kind, AlgorithmKind::local_policy);
  EXPECT_EQ(find_algorithm("orca").kind, AlgorithmKind::local_policy);
  EXPECT_EQ(find_algorithm("oracle").kind, AlgorithmKind::ideal_pursuer);
  for (const char* name : {"greedy", "random", "oracle"}) {
    const AlgorithmInfo& a = find_algorithm(name);
    EXPECT_EQ(a.name, name);
    EXPECT_FALSE(a.description.empty());
    EXPECT_EQ(a.origin(), "swarmbench");
  }
  ASSERT_NE(make_optimizer("random"), nullptr);
  ASSERT_NE(make_policy("greedy"), nullptr);
  EXPECT_EQ(make_policy("oracle")->name(), "oracle");
}

TEST(Registry, AKindIsBuiltOnlyByItsOwnFactory) {
  EXPECT_THROW(make_optimizer("orca"), Error);
  EXPECT_THROW(make_policy("pso"), Error);
}

TEST(Registry, UnknownNameSuggestsTheClosest) {
  try {
    find_algorithm("randon");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--algorithm: unknown 'randon'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'random'"), std::string::npos) << m;
  }
}

ParamValues built_parameters(const AlgorithmInfo& a, const ParamValues& given) {
  return a.kind == AlgorithmKind::searcher ? make_optimizer(a.name, given)->parameters()
                                           : make_policy(a.name, given)->parameters();
}

// An admissible value other than the default: half of it, else one less (integers),
// else the middle of the range.
double other_value(const ParamSpec& p) {
  const double d = p.default_value;
  if (p.kind != ParamKind::real) return p.admits(d - 1) ? d - 1 : d + 1;
  if (d != 0.0 && p.admits(0.5 * d)) return 0.5 * d;
  return 0.5 * (p.range.lo + p.range.hi);
}

// The one declaration holds: every registered algorithm, built with its listed
// defaults, runs with exactly them, and a change of any one parameter reaches it.
TEST(Registry, EveryAlgorithmRunsWithTheParametersItLists) {
  std::size_t checked = 0;
  for (const AlgorithmInfo& a : algorithms()) {
    ParamValues defaults;
    for (const ParamSpec& p : a.params) defaults[p.name] = p.default_value;
    EXPECT_EQ(built_parameters(a, {}), defaults) << a.name;
    for (const ParamSpec& p : a.params) {
      const double v = other_value(p);
      ASSERT_TRUE(p.admits(v)) << a.name << "." << p.name;
      ParamValues expected = defaults;
      expected[p.name] = v;
      EXPECT_EQ(built_parameters(a, {{p.name, v}}), expected) << a.name << "." << p.name << " = " << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50U);
}

}  // namespace
}  // namespace swarmbench
