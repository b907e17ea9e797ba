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

// What a tabu screen consults: the hard constraints only, or the soft ones as well.
enum class ScreenScope { hard, hard_and_soft };

class Objective {
 public:
  virtual ~Objective() = default;
  virtual int dimension() const = 0;  // the rows of a candidate
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  // f(j) = f(column j of X) for every column; X has dimension() rows.
  virtual void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& X,
                        Eigen::Ref<Eigen::VectorXd> f) const = 0;

  // Whether is_tabu() can forbid anything; a screen of an objective without one is never
  // called (and never charged). The default: no screen.
  virtual bool has_tabu_screen() const { return false; }
  // The tabu screen: true when the objective already knows the candidate is forbidden
  // (the step problem's tabu lists). When `culprits` is given it receives one flag per
  // coordinate, set for the coordinates that make x tabu (for the step problem, the
  // robots whose own move is tabu), so a caller can redraw just those. That per-
  // coordinate answer is information a value of f does not give, so optimizers ask only
  // through an Evaluator, which charges each call a fraction of an evaluation
  // (core/evaluator.hpp). `scope` says whether soft constraints (the step problem's
  // revisits) count as tabu or are left to f. The default forbids nothing. Thread-safe
  // like evaluate().
  virtual bool is_tabu(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<std::uint8_t>* culprits = nullptr,
                       ScreenScope scope = ScreenScope::hard_and_soft) const {
    (void)scope;
    if (culprits != nullptr) culprits->assign(static_cast<std::size_t>(x.size()), 0);
    return false;
  }
  // The same answer as is_tabu(), for a caller (the tabu operator after a redraw) whose x
  // differs only in the coordinates flagged in `recheck` from an x whose other
  // coordinates is_tabu() found clear. A separable screen, where a coordinate's verdict
  // depends on that coordinate alone, screens only the flagged ones; the default
  // screens all.
  virtual bool is_tabu_after_redraw(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    const std::vector<std::uint8_t>& recheck,
                                    std::vector<std::uint8_t>* culprits, ScreenScope scope) const {
    (void)recheck;
    return is_tabu(x, culprits, scope);
  }
};

}  // namespace swarmbench
