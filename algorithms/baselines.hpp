#pragma once
// The baselines of protocol §4: greedy, random and the oracle.
#include <string>
#include <vector>

#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/local_policy.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

// Every active robot straight at its predicted goal, at speed min(v, distance): the
// move x = 0 of the step problem, bit for bit, without asking F anything. Registered as
// greedy (a local policy) and, in the ghost world with the true goals, as the oracle.
struct GreedySettings {
  std::string name = "greedy";
};

class GreedyPolicy final : public LocalPolicy {
 public:
  explicit GreedyPolicy(GreedySettings settings) : settings_(std::move(settings)) {}
  std::string name() const override { return settings_.name; }
  std::vector<Vec2> next_positions(const Knowledge& knowledge, const WorldConfig& config) override;

 private:
  GreedySettings settings_;
};

// The warm start, then uniform samples in the box until the budget is spent, each
// through the tabu operator (random-tabu).
struct RandomSettings {
  std::string name = "random";
  TabuSettings tabu;
};

class RandomSearch final : public Optimizer {
 public:
  explicit RandomSearch(RandomSettings settings = {}) : settings_(std::move(settings)) {}
  std::string name() const override { return settings_.name; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  ParamValues parameters() const override;

 private:
  RandomSettings settings_;
};

AlgorithmInfo greedy_info();
AlgorithmInfo random_info(bool tabu);
AlgorithmInfo oracle_info();

}  // namespace swarmbench
