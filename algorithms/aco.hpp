#pragma once
// ACO_R, ant colony optimization for continuous domains (Socha & Dorigo, 2008).
//
// An archive of `archive` solutions ranked by fitness; rank l (from 0) has weight
// exp(-l^2 / (2 q^2 k^2)). Each ant picks a guide solution by weight and samples every
// coordinate from a Gaussian centred on the guide with sd xi times the mean absolute
// distance of the archive to the guide in that coordinate. Samples are reflected into
// the box. Each iteration's ants are evaluated as one batch, merged into the archive,
// and the worst are dropped. The warm start seeds the archive.
#include "algorithms/registry.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

struct AcoSettings {
  int archive = 30;   // k
  int ants = 10;      // samples per iteration
  double q = 0.1;     // locality: small q favours the best ranks
  double xi = 0.85;   // spread
};

class AcoOptimizer final : public Optimizer {
 public:
  explicit AcoOptimizer(AcoSettings settings) : settings_(settings) {}
  std::string name() const override { return "aco"; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  void check_budget(std::size_t budget) const override;

 private:
  AcoSettings settings_;
};

AlgorithmInfo aco_info();

}  // namespace swarmbench
