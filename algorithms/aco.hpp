#pragma once
// ACO_R, ant colony optimization for continuous domains (Socha & Dorigo, 2008).
//
// An archive of `archive` solutions ranked by fitness; rank l (from 0) has weight
// exp(-l^2 / (2 q^2 k^2)). Each ant picks a guide solution by weight and samples every
// coordinate from a Gaussian centred on the guide with sd xi times the mean absolute
// distance of the archive to the guide in that coordinate. Samples are reflected into
// the box. Each iteration's ants pass the tabu operator (aco-tabu), are evaluated as
// one batch, merged into the archive, and the worst are dropped. The warm start seeds
// the archive.
#include <string>

#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

struct AcoSettings {
  std::string name = "aco";
  int archive = 30;   // k; tuned (aco-sweep; BENCHMARKS.md): 10 under world rules 2
  int ants = 10;      // samples per iteration
  double q = 0.1;     // locality: small q favours the best ranks; 0.3 under world rules 2
  double xi = 0.85;   // spread
  TabuSettings tabu;  // the tabu operator on every new sample (off for "aco")
};

class AcoOptimizer final : public Optimizer {
 public:
  explicit AcoOptimizer(AcoSettings settings) : settings_(settings) {}
  std::string name() const override { return settings_.name; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  void check_budget(std::size_t budget) const override;
  ParamValues parameters() const override;

 private:
  AcoSettings settings_;
};

const ParamDeclaration<AcoSettings>& aco_params();
AlgorithmInfo aco_info(bool tabu);

}  // namespace swarmbench
