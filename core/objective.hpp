#pragma once
// The contract every optimizer minimizes.
//
// An Objective is a box-bounded function f: [lower, upper] -> R evaluated in batches:
// column j of X (dimension x k) is one candidate, f(j) its value. Implementations are
// deterministic and thread-safe for concurrent evaluate() calls (const, no shared
// mutable state but atomic counters). Callers must pass finite candidates inside the
// bounds; optimizers never call evaluate() directly but go through an Evaluator,
// which enforces the budget (core/evaluator.hpp).
#include <cstdint>
#include <vector>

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

  // A cheap screen that costs no evaluation: true when the objective already knows the
  // candidate is forbidden (the step problem's tabu lists). When `culprits` is given it
  // receives one flag per coordinate, set for the coordinates that make x tabu (for the
  // step problem, the robots whose own move is tabu), so a caller can redraw just those.
  // Only algorithms that use tabu lists ask; the default forbids nothing. Thread-safe
  // like evaluate().
  virtual bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x,
                       std::vector<std::uint8_t>* culprits = nullptr) const {
    if (culprits != nullptr) culprits->assign(static_cast<std::size_t>(x.size()), 0);
    return false;
  }
};

}  // namespace swarmbench
