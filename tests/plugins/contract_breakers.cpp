// Test plugin: optimizers that each break one clause of the Optimizer contract, so the
// tests can show that `swarmbench check` catches it (tests/installed_plugin.py).
#include <chrono>

#include "algorithms/plugin.hpp"
#include "algorithms/sampling.hpp"

using namespace swarmbench;

namespace {

struct Plain {
  std::string name;
};
const ParamDeclaration<Plain>& no_params() {
  static const ParamDeclaration<Plain> d;
  return d;
}

// Random samples, the warm start never evaluated.
class SkipsWarmStart final : public Optimizer {
 public:
  explicit SkipsWarmStart(Plain s) : s_(std::move(s)) {}
  std::string name() const override { return s_.name; }
  void minimize(Evaluator& ev, const Eigen::MatrixXd&, Rng& rng) override {
    Eigen::VectorXd x(ev.dimension());
    double f = 0.0;
    do uniform_in_box(rng, ev.lower(), ev.upper(), x);
    while (ev.evaluate(x, f));
  }

 private:
  Plain s_;
};

// Seeds itself from the clock instead of the Rng it is given.
class UsesTheClock final : public Optimizer {
 public:
  explicit UsesTheClock(Plain s) : s_(std::move(s)) {}
  std::string name() const override { return s_.name; }
  void minimize(Evaluator& ev, const Eigen::MatrixXd& warm, Rng&) override {
    Eigen::VectorXd f;
    ev.evaluate(warm, f);
    Rng own(static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
    Eigen::VectorXd x(ev.dimension());
    double v = 0.0;
    do uniform_in_box(own, ev.lower(), ev.upper(), x);
    while (ev.evaluate(x, v));
  }

 private:
  Plain s_;
};

}  // namespace

SWARMBENCH_PLUGIN("contract-breakers", "0.1") {
  registrar.add(searcher<SkipsWarmStart>("skips-warm-start", "evaluates random samples only", no_params(), Plain{}));
  registrar.add(searcher<UsesTheClock>("uses-the-clock", "draws from its own clock-seeded engine", no_params(), Plain{}));
}
