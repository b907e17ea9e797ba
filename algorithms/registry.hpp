#pragma once
// The algorithm registry: every optimizer the CLI and experiments can name, with its
// parameters. Adding an algorithm is one new file that defines it and its
// AlgorithmInfo, and one registration line in registry.cpp.
#include <functional>
#include <string>
#include <vector>

#include "algorithms/params.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

struct AlgorithmInfo {
  std::string name;
  std::string description;
  std::vector<ParamSpec> params;
  std::function<OptimizerPtr(const Params&)> make;
  // The oracle plans in the ghost world of the ideal pursuer (protocol §4, §5).
  bool oracle_episode = false;
};

const std::vector<AlgorithmInfo>& algorithms();
// Throws Error("--algorithm: unknown 'x'; did you mean 'y'? known: ...").
const AlgorithmInfo& find_algorithm(const std::string& name);
// Validates the parameters (see Params) and builds the optimizer.
OptimizerPtr make_optimizer(const std::string& name, const ParamValues& params = {});
// Every parameter of the algorithm, the given values validated and the rest defaulted.
ParamValues resolved_params(const std::string& name, const ParamValues& params);

}  // namespace swarmbench
