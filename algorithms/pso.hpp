#pragma once
// Particle swarm optimization with Clerc-Kennedy constriction.
//
// v <- chi v + c1 r1 (p - x) + c2 r2 (l - x), with r1, r2 ~ U[0,1] per coordinate,
// p the particle's best and l the best of its neighbourhood. chi = 0.7298 and
// c1 = c2 = 1.49618 (= chi * 2.05) are the constriction setting. Topology: a ring in
// which each particle is guided by the best memory of the `neighbours` particles on
// each side, not its own (L-best-k, as pagmo2's lbest); 0 means the whole swarm
// (gbest). Initial velocities ~ U[-vmax, vmax] times the box width, and velocities are
// clamped there. Bound handling: a coordinate leaving the box is put on the bound and
// its velocity zeroed (absorbing walls). Synchronous by default: the whole swarm moves,
// then is evaluated as one batch; synchronous = 0 moves and evaluates one particle at a
// time, so later particles see earlier ones' new memories (pagmo2's schedule). The
// warm start seeds the first particles. pso-tabu passes every moved particle through
// the tabu operator before it is evaluated; a redrawn coordinate moves the particle,
// and a dropped particle keeps its memory and velocity.
#include <string>

#include "algorithms/registry.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

struct PsoSettings {
  std::string name = "pso";
  int particles = 60;
  double chi = 0.7298;
  double c1 = 1.49618;
  double c2 = 1.49618;
  int neighbours = 0;
  double vmax = 0.05;
  bool synchronous = true;
  TabuSettings tabu;  // the tabu operator on every moved particle (off for "pso")
};

class PsoOptimizer final : public Optimizer {
 public:
  explicit PsoOptimizer(PsoSettings settings) : settings_(settings) {}
  std::string name() const override { return settings_.name; }
  void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) override;
  void check_budget(std::size_t budget) const override;
  ParamValues parameters() const override;

 private:
  PsoSettings settings_;
};

const ParamDeclaration<PsoSettings>& pso_params();
AlgorithmInfo pso_info(bool tabu);

}  // namespace swarmbench
