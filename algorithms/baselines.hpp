#pragma once
// The baselines of protocol §4: greedy, random and the oracle.
#include "algorithms/registry.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

// x = 0 (heads straight at the predicted goal): one evaluation, no search.
class GreedyOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "greedy"; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
};

// The warm start, then uniform samples in the box until the budget is spent.
class RandomSearch final : public Optimizer {
 public:
  std::string name() const override { return "random"; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
};

AlgorithmInfo greedy_info();
AlgorithmInfo random_info();
AlgorithmInfo oracle_info();

}  // namespace swarmbench
