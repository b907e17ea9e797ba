#pragma once
// The Optimizer contract: the only thing algorithms/ knows of core/.
//
// minimize() searches the Evaluator's box for a low value of its objective. It may
// assume nothing of the objective but determinism and the bounds; it must evaluate
// only through the Evaluator, whose budget is a hard limit enforced outside the
// algorithm; and its answer is the Evaluator's best point, never a value of its own.
// warm_start holds candidates (columns) that a searching algorithm evaluates first,
// identical for every algorithm on the same step (protocol §3): x = 0, then the
// previous step's choice. All randomness comes from `rng`, so a result is a pure
// function of (objective, budget, warm start, rng state).
//
// parameters() reports the values of the algorithm's declared parameters that this
// instance runs with (algorithms/params.hpp), so a test can hold every registered
// algorithm to the defaults it lists.
//
// Thread-safety: an Optimizer instance may keep state between calls and must not be
// shared between threads; distinct instances are independent.
//
// A planner that decides from what the team knows, without searching F, is not an
// Optimizer but a LocalPolicy (core/local_policy.hpp).
#include <cstddef>
#include <map>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "core/evaluator.hpp"
#include "core/random.hpp"

namespace swarmbench {

// An algorithm's parameter values by name (a choice parameter holds its index).
using ParamValues = std::map<std::string, double>;

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string name() const = 0;
  virtual void minimize(Evaluator& evaluator, const Eigen::MatrixXd& warm_start, Rng& rng) = 0;

  // Throws Error, naming the parameter and its allowed range, when the algorithm's
  // settings cannot work within `budget` evaluations per call (say, a population larger
  // than the budget). Called before a run with the smallest budget it will be given.
  virtual void check_budget(std::size_t /*budget*/) const {}

  virtual ParamValues parameters() const { return {}; }
};

using OptimizerPtr = std::unique_ptr<Optimizer>;

}  // namespace swarmbench
