#pragma once
// The (1+1)-ES with the 1/5th success rule (Rechenberg 1973; the per-step form of
// Kern et al. 2004), a minimal searcher that any population method should beat.
//
// The parent is the best of the warm start. Each step draws one child
// y = parent + sigma * width * N(0, I), reflected into the box, passes it through the
// tabu operator (es-tabu), evaluates it, and keeps it if f(y) <= f(parent). The step
// size follows the success rule: ln sigma += (success - 1/5) / (0.8 d), with damping
// d = damping * (1 + D/2) in dimension D, so sigma is stationary at a 1/5 success rate.
// sigma stays in [1e-12, 1] of the box width. One evaluation per step.
#include <string>

#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

struct EsSettings {
  std::string name = "es";
  double sigma0 = 0.1;   // initial step, as a fraction of the box width
  double damping = 1.0;  // multiplies 1 + D/2
  TabuSettings tabu;     // the tabu operator on every child (off for "es")
};

class EsOptimizer final : public Optimizer {
 public:
  explicit EsOptimizer(EsSettings settings) : settings_(std::move(settings)) {}
  std::string name() const override { return settings_.name; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  ParamValues parameters() const override;

 private:
  EsSettings settings_;
};

const ParamDeclaration<EsSettings>& es_params();
AlgorithmInfo es_info(bool tabu);

}  // namespace swarmbench
