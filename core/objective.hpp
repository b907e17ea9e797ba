#pragma once
// The contract every optimizer minimizes.
//
// An Objective is a box-bounded function f: [lower, upper] -> R evaluated in batches:
// column j of X (dimension x k) is one candidate, f(j) its value. Implementations are
// deterministic and thread-safe for concurrent evaluate() calls (const, no shared
// mutable state but atomic counters). Callers must pass finite candidates inside the
// bounds; optimizers never call evaluate() directly but go through an Evaluator,
// which enforces the budget (core/evaluator.hpp).
#include <Eigen/Core>

namespace swarmbench {

class Objective {
 public:
  virtual ~Objective() = default;
  virtual int dimension() const = 0;
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  virtual void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                        Eigen::Ref<Eigen::VectorXd> f) const = 0;
};

}  // namespace swarmbench
