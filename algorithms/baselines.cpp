#include "algorithms/baselines.hpp"

#include "algorithms/sampling.hpp"
#include "algorithms/tabu_screen.hpp"

namespace swarmbench {

void GreedyOptimizer::minimize(Evaluator& evaluator, const Eigen::MatrixXd& /*warm_start*/,
                               Rng& /*rng*/) {
  double f = 0.0;
  evaluator.evaluate(Eigen::VectorXd::Zero(evaluator.dimension()), f);
}

void RandomSearch::minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) {
  Eigen::VectorXd f;
  evaluator.evaluate(warm_start, f);
  TabuScreen screen(tabu_, evaluator, rng);
  constexpr Eigen::Index batch = 32;
  Eigen::MatrixXd X(evaluator.dimension(), batch);
  std::vector<Eigen::Index> kept;
  while (evaluator.remaining() > 0) {
    const auto k = std::min<Eigen::Index>(batch, static_cast<Eigen::Index>(evaluator.remaining()));
    for (Eigen::Index j = 0; j < k; ++j) uniform_in_box(rng, evaluator.lower(), evaluator.upper(), X.col(j));
    const Eigen::Index admitted = screen.admit_columns(X.leftCols(k), kept);
    evaluator.evaluate(X.leftCols(admitted), f);
  }
}

AlgorithmInfo greedy_info() {
  return {"greedy", "heads straight at the predicted goal (x = 0); no search", {},
          [](const Params&) { return std::make_unique<GreedyOptimizer>(); }, false};
}

AlgorithmInfo random_info(bool tabu) {
  return with_tabu_screen({"random", "uniform random search in the box at the full budget", {},
                           [](const Params& p) { return std::make_unique<RandomSearch>(p.algorithm(), tabu_settings(p)); },
                           false},
                          tabu);
}

AlgorithmInfo oracle_info() {
  return {"oracle", "ideal pursuer: straight at the true goal, obstacles and teammates ignored", {},
          [](const Params&) { return std::make_unique<GreedyOptimizer>(); }, true};
}

}  // namespace swarmbench
