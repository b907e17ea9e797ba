#pragma once
// An objective that forwards to a step problem and keeps every question asked, and the
// replay of those questions alone: what a step spends outside F and the screen is its
// time minus the replay's (bench/micro's StepOverhead, bench/pagmo_step's overheads).
#include <chrono>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "core/objective.hpp"
#include "core/step_problem.hpp"

namespace swarmbench {

// The numerics the benchmarks measure the core at (core/numerics.hpp); the references
// run at v1, as they first ran.
inline constexpr Numerics bench_numerics = Numerics::v2;

// Forwards to the step problem and keeps every question asked, to replay them alone.
class Recorder final : public Objective {
 public:
  explicit Recorder(const StepProblem& p) : p_(p) {}
  int dimension() const override { return p_.dimension(); }
  Eigen::VectorXd lower_bounds() const override { return p_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return p_.upper_bounds(); }
  void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> f) const override {
    evaluated.emplace_back(X);
    order.push_back(false);
    p_.evaluate(X, f);
  }
  bool has_tabu_screen() const override { return true; }
  bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits,
               ScreenScope scope) const override {
    screened.push_back({x, {}, scope});
    order.push_back(true);
    return p_.is_tabu(x, culprits, scope);
  }
  bool is_tabu_after_redraw(const Eigen::Ref<const Eigen::VectorXd>& x, const std::vector<std::uint8_t>& recheck,
                            std::vector<std::uint8_t>* culprits, ScreenScope scope) const override {
    screened.push_back({x, recheck, scope});
    order.push_back(true);
    return p_.is_tabu_after_redraw(x, recheck, culprits, scope);
  }
  struct Call {
    Eigen::VectorXd x;
    std::vector<std::uint8_t> recheck;
    ScreenScope scope;
  };
  mutable std::vector<Eigen::MatrixXd> evaluated;  // each batch as asked
  mutable std::vector<Call> screened;
  mutable std::vector<bool> order;  // per question: a screen call (true) or a batch of F

 private:
  const StepProblem& p_;
};

// Seconds to ask `p` every question `rec` kept, in the order asked (F reuses positions
// the screen computed just before, so the order is part of what F costs).
inline double replay_seconds(const StepProblem& p, const Recorder& rec) {
  Eigen::Index widest = 0;
  for (const Eigen::MatrixXd& X : rec.evaluated) widest = std::max(widest, X.cols());
  Eigen::VectorXd f(widest);
  std::vector<std::uint8_t> culprits;
  std::size_t batch = 0;
  std::size_t screen = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const bool is_screen : rec.order) {
    if (!is_screen) {
      const Eigen::MatrixXd& X = rec.evaluated[batch++];
      p.evaluate(X, f.head(X.cols()));
      continue;
    }
    const Recorder::Call& c = rec.screened[screen++];
    benchmark::DoNotOptimize(c.recheck.empty() ? p.is_tabu(c.x, &culprits, c.scope)
                                               : p.is_tabu_after_redraw(c.x, c.recheck, &culprits, c.scope));
  }
  benchmark::DoNotOptimize(f.data());
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace swarmbench
