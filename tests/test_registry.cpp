#include "algorithms/registry.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

TEST(Registry, ListsTheBaselines) {
  for (const char* name : {"greedy", "random", "oracle"}) {
    const AlgorithmInfo& a = find_algorithm(name);
    EXPECT_EQ(a.name, name);
    EXPECT_FALSE(a.description.empty());
    ASSERT_NE(make_optimizer(name), nullptr);
  }
  EXPECT_TRUE(find_algorithm("oracle").oracle_episode);
  EXPECT_FALSE(find_algorithm("random").oracle_episode);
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

}  // namespace
}  // namespace swarmbench
