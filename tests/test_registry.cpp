#include "algorithms/registry.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/local_policy.hpp"
#include "experiments/contract_check.hpp"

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

// The one declaration holds: every registered algorithm, built with its listed
// defaults, runs with exactly them, and a change of any one parameter reaches it.
TEST(Registry, EveryAlgorithmRunsWithTheParametersItLists) {
  std::size_t parameters = 0;
  for (const AlgorithmInfo& a : algorithms()) {
    const ContractCheck c = check_parameters(a.name);
    EXPECT_TRUE(c.passed) << a.name << ": " << c.detail;
    parameters += a.params.size();
  }
  EXPECT_GT(parameters, 50U);
}

}  // namespace
}  // namespace swarmbench
