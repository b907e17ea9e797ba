#include "algorithms/baselines.hpp"

namespace swarmbench {

void GreedyOptimizer::minimize(Evaluator& evaluator, const Eigen::MatrixXd& /*warm_start*/,
                               Rng& /*rng*/) {
  double f = 0.0;
  evaluator.evaluate(Eigen::VectorXd::Zero(evaluator.dimension()), f);
}

void RandomSearch::minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) {
  Eigen::VectorXd f;
  evaluator.evaluate(warm_start, f);
  const Eigen::Index d = evaluator.dimension();
  constexpr Eigen::Index batch = 32;
  Eigen::MatrixXd X(d, batch);
  while (evaluator.remaining() > 0) {
    const auto k = std::min<Eigen::Index>(batch, static_cast<Eigen::Index>(evaluator.remaining()));
    for (Eigen::Index j = 0; j < k; ++j) {
      for (Eigen::Index i = 0; i < d; ++i) X(i, j) = rng.uniform(evaluator.lower()(i), evaluator.upper()(i));
    }
    evaluator.evaluate(X.leftCols(k), f);
  }
}

}  // namespace swarmbench
