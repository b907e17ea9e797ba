#pragma once
// The baselines of protocol §4: greedy, random and the oracle.
#include <string>

#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

// x = 0 (heads straight at the predicted goal): one evaluation, no search.
class GreedyOptimizer final : public Optimizer {
 public:
  std::string name() const override { return "greedy"; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
};

// The warm start, then uniform samples in the box until the budget is spent, each
// through the tabu operator (random-tabu).
class RandomSearch final : public Optimizer {
 public:
  explicit RandomSearch(std::string name = "random", TabuSettings tabu = {}) : name_(std::move(name)), tabu_(tabu) {}
  std::string name() const override { return name_; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;

 private:
  std::string name_;
  TabuSettings tabu_;
};

AlgorithmInfo greedy_info();
AlgorithmInfo random_info(bool tabu);
AlgorithmInfo oracle_info();

}  // namespace swarmbench
