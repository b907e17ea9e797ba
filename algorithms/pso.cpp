#include "algorithms/pso.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "algorithms/sampling.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/error.hpp"

namespace swarmbench {

void PsoOptimizer::check_budget(std::size_t budget) const {
  require_within_budget(settings_.name, "particles", settings_.particles, 2, budget);
}

// Kept whole: the move, the memory and both update orders (the whole swarm, or one
// particle at a time) share the swarm's state (X, V, P, pf), which each part would take.
void PsoOptimizer::minimize(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng) {
  const Eigen::Index d = ev.dimension();
  const Eigen::Index n = settings_.particles;
  const Eigen::VectorXd& lo = ev.lower();
  const Eigen::VectorXd& hi = ev.upper();
  const Eigen::VectorXd vmax = settings_.vmax * (hi - lo);
  Eigen::MatrixXd X(d, n);
  Eigen::MatrixXd V(d, n);
  TabuScreen screen(settings_.tabu, ev, rng);
  Eigen::VectorXd f;
  const Eigen::Index evaluated = initial_population(ev, screen, rng, warm_start, X, f);
  for (Eigen::Index j = 0; j < n; ++j) uniform_in_box(rng, -vmax, vmax, V.col(j));
  if (evaluated < n) return;
  Eigen::MatrixXd P = X;
  Eigen::VectorXd pf = f;

  const Eigen::Index k = settings_.neighbours;
  const bool global = k == 0 || 2 * k + 1 >= n;  // the ring covers everyone: one best for all
  auto neighbourhood_best = [&](Eigen::Index i) {
    if (global) {
      Eigen::Index best = 0;
      pf.minCoeff(&best);
      return best;
    }
    // The ring's neighbours on either side, not the particle itself (L-best-k).
    Eigen::Index best = ((i - k) % n + n) % n;
    for (Eigen::Index o = -k; o <= k; ++o) {
      const Eigen::Index j = ((i + o) % n + n) % n;
      if (o != 0 && pf(j) < pf(best)) best = j;
    }
    return best;
  };

  auto move = [&](Eigen::Index i, Eigen::Index g) {
    for (Eigen::Index c = 0; c < d; ++c) {
      const double r1 = rng.uniform();
      const double r2 = rng.uniform();
      double v = settings_.chi * V(c, i) + settings_.c1 * r1 * (P(c, i) - X(c, i)) +
                 settings_.c2 * r2 * (P(c, g) - X(c, i));
      v = std::clamp(v, -vmax(c), vmax(c));
      double x = X(c, i) + v;
      if (x < lo(c) || x > hi(c)) {
        x = std::clamp(x, lo(c), hi(c));
        v = 0.0;
      }
      X(c, i) = x;
      V(c, i) = v;
    }
  };
  auto remember = [&](Eigen::Index i, double fi) {
    if (fi <= pf(i)) {
      pf(i) = fi;
      P.col(i) = X.col(i);
    }
  };

  std::vector<Eigen::Index> guide(static_cast<std::size_t>(n));
  std::vector<Eigen::Index> kept;
  Eigen::MatrixXd batch(d, n);
  while (ev.remaining() > 0) {
    if (settings_.synchronous) {
      if (global) {
        std::fill(guide.begin(), guide.end(), neighbourhood_best(0));
      } else {
        for (Eigen::Index i = 0; i < n; ++i) guide[static_cast<std::size_t>(i)] = neighbourhood_best(i);
      }
      for (Eigen::Index i = 0; i < n; ++i) move(i, guide[static_cast<std::size_t>(i)]);
      // The screen may move a particle (redrawn coordinates); a dropped one keeps its memory.
      batch = X;
      const Eigen::Index admitted = screen.admit_columns(batch, kept);
      const auto got = static_cast<Eigen::Index>(ev.evaluate(batch.leftCols(admitted), f));
      for (Eigen::Index a = 0; a < got; ++a) {
        const Eigen::Index i = kept[static_cast<std::size_t>(a)];
        X.col(i) = batch.col(a);
        remember(i, f(a));
      }
    } else {
      for (Eigen::Index i = 0; i < n && ev.remaining() > 0; ++i) {
        move(i, neighbourhood_best(i));
        if (!screen.admit(X.col(i))) continue;
        double fi = 0.0;
        if (ev.evaluate(Eigen::VectorXd(X.col(i)), fi)) remember(i, fi);
      }
    }
  }
}

const ParamDeclaration<PsoSettings>& pso_params() {
  using S = PsoSettings;
  static const auto d =
      ParamDeclaration<S>()
          .integer("particles", &S::particles, Range::closed(2, 10000), "swarm size (<= the per-call budget)")
          .real("chi", &S::chi, Range::open_closed(0, 1), "constriction factor, multiplies the velocity")
          .real("c1", &S::c1, Range::closed(0, 10), "cognitive coefficient (toward the particle's best)")
          .real("c2", &S::c2, Range::closed(0, 10), "social coefficient (toward the neighbourhood's best)")
          .integer("neighbours", &S::neighbours, Range::closed(0, 5000), "ring neighbours on each side; 0 = global best")
          .real("vmax", &S::vmax, Range::open_closed(0, 10), "velocity clamp as a fraction of the box width")
          .flag("synchronous", &S::synchronous,
                "1: move the whole swarm, then evaluate it as one batch; 0: one particle at a time")
          .include(&S::tabu, tabu_params());
  return d;
}

ParamValues PsoOptimizer::parameters() const { return pso_params().read(settings_); }

AlgorithmInfo pso_info(bool tabu) {
  return with_tabu_screen(
      searcher<PsoOptimizer>("pso", "constriction PSO (Clerc-Kennedy), global best or ring topology, absorbing bounds",
                             pso_params()),
      tabu);
}

}  // namespace swarmbench
