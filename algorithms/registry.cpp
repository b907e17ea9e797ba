#include "algorithms/registry.hpp"

#include <fmt/format.h>

#include "algorithms/aco.hpp"
#include "algorithms/baselines.hpp"
#include "algorithms/es.hpp"
#include "algorithms/hbmo.hpp"
#include "algorithms/orca.hpp"
#include "algorithms/pso.hpp"
#include "core/error.hpp"

namespace swarmbench {

const std::vector<AlgorithmInfo>& algorithms() {
  // One line per algorithm.
  static const std::vector<AlgorithmInfo> all{
      hbmo_info(/*tabu=*/true),  hbmo_info(/*tabu=*/false),
      aco_info(/*tabu=*/false),  aco_info(/*tabu=*/true),
      pso_info(/*tabu=*/false),  pso_info(/*tabu=*/true),
      es_info(/*tabu=*/false),   es_info(/*tabu=*/true),
      random_info(/*tabu=*/false), random_info(/*tabu=*/true),
      greedy_info(),
      oracle_info(),
      orca_info(),
  };
  return all;
}

const AlgorithmInfo& find_algorithm(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) {
    if (a.name == name) return a;
    names.push_back(a.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(fmt::format("--algorithm: unknown '{}'; did you mean '{}'? known: {}", name,
                          closest_name(name, names), known));
}

ParamValues resolved_params(const std::string& name, const ParamValues& params) {
  const AlgorithmInfo& info = find_algorithm(name);
  return Params(info.name, info.params, params).values();
}

OptimizerPtr make_optimizer(const std::string& name, const ParamValues& params) {
  const AlgorithmInfo& info = find_algorithm(name);
  return info.make(Params(info.name, info.params, params));
}

}  // namespace swarmbench
