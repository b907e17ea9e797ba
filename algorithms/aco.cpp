#include "algorithms/aco.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "algorithms/sampling.hpp"
#include "algorithms/tabu_screen.hpp"
#include "core/error.hpp"

namespace swarmbench {

void AcoOptimizer::check_budget(std::size_t budget) const {
  require_within_budget(settings_.name, "archive", settings_.archive, 2, budget);
}

namespace {

// The archive's rank weights, a Gaussian in the rank l with spread q * k, as running
// sums: a guide is drawn by where a uniform number in [0, back()) falls.
std::vector<double> cumulative_rank_weights(Eigen::Index filled, double q) {
  std::vector<double> cumulative(static_cast<std::size_t>(filled));
  double total = 0.0;
  const double qk = q * static_cast<double>(filled);
  for (Eigen::Index l = 0; l < filled; ++l) {
    total += std::exp(-static_cast<double>(l * l) / (2.0 * qk * qk));
    cumulative[static_cast<std::size_t>(l)] = total;
  }
  return cumulative;
}

// `order`: the first `count` indices of `by`, by value, ties in index order.
void rank_by(std::vector<Eigen::Index>& order, const Eigen::VectorXd& by, Eigen::Index count) {
  order.resize(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return by(a) < by(b); });
}

// The new archive is the best `filled` of archive and ants, ties to the archive (a
// stable sort of the two, archive first). Counts the ants that enter, then merges from
// the back, where no archive column is overwritten before it is moved. `order` ranks
// the `got` evaluated ants.
void merge_ants(Eigen::MatrixXd& X, Eigen::VectorXd& f, const Eigen::MatrixXd& ants, const Eigen::VectorXd& ant_f,
                const std::vector<Eigen::Index>& order, Eigen::Index got) {
  const Eigen::Index filled = X.cols();
  Eigen::Index enter = 0;
  for (Eigen::Index a = 0, l = 0; a < got && a + l < filled;) {
    if (ant_f(order[static_cast<std::size_t>(a)]) < f(l)) {
      ++a;
      ++enter;
    } else {
      ++l;
    }
  }
  for (Eigen::Index pos = filled - 1, l = filled - enter - 1, a = enter - 1; a >= 0; --pos) {
    const Eigen::Index ant = order[static_cast<std::size_t>(a)];
    if (l >= 0 && f(l) > ant_f(ant)) {
      X.col(pos) = X.col(l);
      f(pos) = f(l--);
    } else {
      X.col(pos) = ants.col(ant);
      f(pos) = ant_f(ant);
      --a;
    }
  }
}

}  // namespace

void AcoOptimizer::minimize(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng) {
  const Eigen::Index d = ev.dimension();
  const auto k = static_cast<Eigen::Index>(settings_.archive);
  // The archive: columns of X ranked by f (after the first sort).
  Eigen::MatrixXd X(d, k);
  Eigen::VectorXd f;
  TabuScreen screen(settings_.tabu, ev, rng);
  const Eigen::Index filled = initial_population(ev, screen, rng, warm_start, X, f);
  if (filled < 2) return;
  X.conservativeResize(d, filled);
  const std::vector<double> cumulative = cumulative_rank_weights(filled, settings_.q);
  const double total = cumulative.back();

  // First ranking of the archive; afterwards ranked ants are merged into it in place.
  std::vector<Eigen::Index> order;
  {
    rank_by(order, f, filled);
    const Eigen::MatrixXd first = X;
    const Eigen::VectorXd first_f = f;
    for (Eigen::Index l = 0; l < filled; ++l) {
      X.col(l) = first.col(order[static_cast<std::size_t>(l)]);
      f(l) = first_f(order[static_cast<std::size_t>(l)]);
    }
  }

  const Eigen::Index m = settings_.ants;
  Eigen::MatrixXd ants(d, m);
  Eigen::VectorXd ant_f;
  std::vector<Eigen::Index> kept;
  // sigma(i, guide) depends on the archive only, so it is computed once per guide drawn.
  Eigen::MatrixXd sigma(d, filled);
  std::vector<std::uint8_t> has_sigma(static_cast<std::size_t>(filled));
  while (ev.remaining() > 0) {
    std::fill(has_sigma.begin(), has_sigma.end(), 0);
    for (Eigen::Index a = 0; a < m; ++a) {
      const double pick = rng.uniform() * total;
      const auto guide = static_cast<Eigen::Index>(
          std::upper_bound(cumulative.begin(), cumulative.end() - 1, pick) - cumulative.begin());
      if (has_sigma[static_cast<std::size_t>(guide)] == 0) {
        // sigma(i, guide) = xi * sum_l |X(i, l) - X(i, guide)| / (k - 1), the sum taken
        // over l in order, a whole column at a time (contiguous, so it vectorizes across
        // i; each i's sum is still the same additions in the same order).
        auto spread = sigma.col(guide);
        spread = (X.col(0) - X.col(guide)).cwiseAbs();
        for (Eigen::Index l = 1; l < filled; ++l) spread += (X.col(l) - X.col(guide)).cwiseAbs();
        spread = settings_.xi * spread.array() / static_cast<double>(filled - 1);
        has_sigma[static_cast<std::size_t>(guide)] = 1;
      }
      for (Eigen::Index i = 0; i < d; ++i) ants(i, a) = X(i, guide) + sigma(i, guide) * rng.normal();
      reflect_into_box(ants.col(a), ev.lower(), ev.upper());
    }
    const Eigen::Index admitted = screen.admit_columns(ants, kept);
    const auto got = static_cast<Eigen::Index>(ev.evaluate(ants.leftCols(admitted), ant_f));
    rank_by(order, ant_f, got);
    merge_ants(X, f, ants, ant_f, order, got);
  }
}

const ParamDeclaration<AcoSettings>& aco_params() {
  using S = AcoSettings;
  static const auto d =
      ParamDeclaration<S>()
          .integer("archive", &S::archive, Range::closed(2, 10000), "archive size k (<= the per-call budget)")
          .integer("ants", &S::ants, Range::closed(1, 10000), "ants sampled (and evaluated as one batch) per iteration")
          .real("q", &S::q, Range::open_closed(0, 10), "locality of the rank weights; small q favours the best")
          .real("xi", &S::xi, Range::open_closed(0, 10), "spread: sd as a multiple of the mean distance to the guide")
          .include(&S::tabu, tabu_params());
  return d;
}

ParamValues AcoOptimizer::parameters() const { return aco_params().read(settings_); }

AlgorithmInfo aco_info(bool tabu) {
  return with_tabu_screen(
      searcher<AcoOptimizer>("aco", "ACO_R: Gaussian-kernel ant colony over a ranked solution archive (Socha & Dorigo 2008)",
                             aco_params()),
      tabu);
}

}  // namespace swarmbench
