// DE/rand/1/bin (Storn & Price, 1997) as a swarmbench plugin: the settings, their
// declaration, the optimizer and its registration. Every fitness goes through the
// Evaluator, which meters the budget; the answer is the Evaluator's best point.
#include <algorithm>

#include "algorithms/plugin.hpp"
#include "algorithms/sampling.hpp"

using namespace swarmbench;

struct DeSettings {
  std::string name = "de";
  int population = 20;
  double f = 0.5;   // differential weight
  double cr = 0.9;  // crossover rate
};

const ParamDeclaration<DeSettings>& de_params() {
  static const auto d = ParamDeclaration<DeSettings>()
                            .integer("population", &DeSettings::population, Range::closed(4, 10000), "population size")
                            .real("f", &DeSettings::f, Range::open_closed(0, 2), "differential weight F")
                            .real("cr", &DeSettings::cr, Range::closed(0, 1), "crossover rate CR");
  return d;
}

class De final : public Optimizer {
 public:
  explicit De(DeSettings s) : s_(std::move(s)) {}
  std::string name() const override { return s_.name; }
  ParamValues parameters() const override { return de_params().read(s_); }
  void check_budget(std::size_t budget) const override {
    require_within_budget(s_.name, "population", s_.population, 4, budget);  // one population must fit
  }

  void minimize(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng) override {
    const Eigen::Index d = ev.dimension(), n = s_.population;
    Eigen::MatrixXd x(d, n);
    const Eigen::Index w = std::min(warm_start.cols(), n);
    x.leftCols(w) = warm_start.leftCols(w);  // the warm start is evaluated first
    for (Eigen::Index i = w; i < n; ++i) uniform_in_box(rng, ev.lower(), ev.upper(), x.col(i));
    Eigen::VectorXd fx;
    if (ev.evaluate(x, fx) < static_cast<std::size_t>(n)) return;
    Eigen::VectorXd trial(d);
    while (ev.remaining() > 0) {
      for (Eigen::Index i = 0; i < n && ev.remaining() > 0; ++i) {
        Eigen::Index a, b, c;
        do a = static_cast<Eigen::Index>(rng.below(n)); while (a == i);
        do b = static_cast<Eigen::Index>(rng.below(n)); while (b == i || b == a);
        do c = static_cast<Eigen::Index>(rng.below(n)); while (c == i || c == a || c == b);
        const auto forced = static_cast<Eigen::Index>(rng.below(d));
        for (Eigen::Index k = 0; k < d; ++k) {
          const bool cross = k == forced || rng.uniform() < s_.cr;
          trial(k) = cross ? x(k, a) + s_.f * (x(k, b) - x(k, c)) : x(k, i);
        }
        reflect_into_box(trial, ev.lower(), ev.upper());
        double ft = 0.0;
        if (ev.evaluate(trial, ft) && ft <= fx(i)) {
          x.col(i) = trial;
          fx(i) = ft;
        }
      }
    }
  }

 private:
  DeSettings s_;
};

SWARMBENCH_PLUGIN("custom-de", "1.0") {
  registrar.add(searcher<De>("de", "DE/rand/1/bin (Storn & Price 1997), an example plugin", de_params()));
}
