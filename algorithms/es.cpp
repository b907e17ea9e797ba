#include "algorithms/es.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/sampling.hpp"

namespace swarmbench {

void EsOptimizer::minimize(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng) {
  const Eigen::Index d = ev.dimension();
  const Eigen::VectorXd width = ev.upper() - ev.lower();
  TabuScreen screen(settings_.tabu, ev, rng);
  Eigen::VectorXd parent(d);
  double parent_f = 0.0;
  Eigen::VectorXd f;
  if (warm_start.cols() > 0 && ev.evaluate(warm_start, f) > 0) {
    Eigen::Index best = 0;
    f.minCoeff(&best);
    parent = warm_start.col(best);
    parent_f = f(best);
  } else {
    do {
      uniform_in_box(rng, ev.lower(), ev.upper(), parent);
    } while (!screen.admit(parent));
    if (!ev.evaluate(parent, parent_f)) return;
  }
  const double damping = settings_.damping * (1.0 + static_cast<double>(d) / 2.0);
  double sigma = settings_.sigma0;
  Eigen::VectorXd child(d);
  while (ev.remaining() > 0) {
    for (Eigen::Index i = 0; i < d; ++i) child(i) = parent(i) + sigma * width(i) * rng.normal();
    reflect_into_box(child, ev.lower(), ev.upper());
    if (!screen.admit(child)) continue;
    double child_f = 0.0;
    if (!ev.evaluate(child, child_f)) return;
    const bool success = child_f <= parent_f;
    if (success) {
      parent = child;
      parent_f = child_f;
    }
    sigma = std::clamp(sigma * std::exp(((success ? 1.0 : 0.0) - 0.2) / (0.8 * damping)), 1e-12, 1.0);
  }
}

const ParamDeclaration<EsSettings>& es_params() {
  using S = EsSettings;
  static const auto d =
      ParamDeclaration<S>()
          .real("sigma0", &S::sigma0, Range::open_closed(0, 1), "initial step size as a fraction of the box width")
          .real("damping", &S::damping, Range::open_closed(0, 100), "step-size damping, a multiple of 1 + D/2")
          .include(&S::tabu, tabu_params());
  return d;
}

ParamValues EsOptimizer::parameters() const { return es_params().read(settings_); }

AlgorithmInfo es_info(bool tabu) {
  return with_tabu_screen(searcher<EsOptimizer>("es", "(1+1)-ES with the 1/5th success rule", es_params()), tabu);
}

}  // namespace swarmbench
