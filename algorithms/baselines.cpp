#include "algorithms/baselines.hpp"

#include <algorithm>

#include "algorithms/sampling.hpp"
#include "algorithms/tabu_screen.hpp"

namespace swarmbench {
namespace {

const ParamDeclaration<GreedySettings>& greedy_params() {
  static const ParamDeclaration<GreedySettings> d;
  return d;
}

const ParamDeclaration<RandomSettings>& random_params() {
  static const auto d = ParamDeclaration<RandomSettings>().include(&RandomSettings::tabu, tabu_params());
  return d;
}

}  // namespace

std::vector<Vec2> GreedyPolicy::next_positions(const Knowledge& k, const WorldConfig& config) {
  std::vector<Vec2> next = k.robots;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (k.active[i] == 0) continue;
    const Vec2& p = k.robots[i];
    const Vec2& g = k.goals_next[i];
    next[i] = step_along(p, bearing(p, g), std::min(config.robot_speed, (p - g).norm()));
  }
  return next;
}

void RandomSearch::minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) {
  Eigen::VectorXd f;
  evaluator.evaluate(warm_start, f);
  TabuScreen screen(settings_.tabu, evaluator, rng);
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

ParamValues RandomSearch::parameters() const { return random_params().read(settings_); }

AlgorithmInfo greedy_info() {
  return policy<GreedyPolicy>("greedy", "heads straight at the predicted goal (the move x = 0); no search",
                              greedy_params());
}

AlgorithmInfo random_info(bool tabu) {
  return with_tabu_screen(
      searcher<RandomSearch>("random", "uniform random search in the box at the full budget", random_params()), tabu);
}

AlgorithmInfo oracle_info() {
  return policy<GreedyPolicy>("oracle", "ideal pursuer: straight at the true goal, obstacles and teammates ignored",
                              greedy_params(), GreedySettings{"oracle"}, AlgorithmKind::ideal_pursuer);
}

}  // namespace swarmbench
