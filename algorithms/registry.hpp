#pragma once
// The algorithm registry: every optimizer the CLI and experiments can name.
// Adding an algorithm is one new file that defines it and one registration line in
// registry.cpp.
#include <functional>
#include <string>
#include <vector>

#include "core/optimizer.hpp"

namespace swarmbench {

struct AlgorithmInfo {
  std::string name;
  std::string description;
  std::function<OptimizerPtr()> make;
  // The oracle plans in the ghost world of the ideal pursuer (protocol §4, §5).
  bool oracle_episode = false;
};

const std::vector<AlgorithmInfo>& algorithms();
// Throws Error("--algorithm: unknown 'x'; did you mean 'y'? known: ...").
const AlgorithmInfo& find_algorithm(const std::string& name);

}  // namespace swarmbench
