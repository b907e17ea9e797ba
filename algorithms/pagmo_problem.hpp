#pragma once
// pagmo2's algorithms on our Evaluator: the user-defined problem (UDP) and the metered run.
//
// EvaluatorProblem is a pagmo UDP whose fitness() is one Evaluator::evaluate, with the
// Evaluator's bounds; pagmo copies its problem, so it holds a pointer. When the budget is
// spent it throws a private exception instead of evaluating, which search_with_pagmo
// catches: no candidate beyond the budget is ever evaluated, and the Evaluator keeps the
// best.
// It declares itself not thread-safe, so pagmo would refuse to evaluate it in parallel.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <pagmo/algorithm.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include "core/evaluator.hpp"
#include "core/random.hpp"

namespace swarmbench {

class EvaluatorProblem {
 public:
  EvaluatorProblem() = default;  // pagmo requires a default constructor
  explicit EvaluatorProblem(Evaluator* evaluator) : ev_(evaluator) {}
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "swarmbench objective"; }

 private:
  Evaluator* ev_ = nullptr;
};

// A pagmo algorithm seeded with `seed` whose generations are sized for `remaining`
// evaluations.
using MakeAlgorithm = std::function<pagmo::algorithm(unsigned seed, std::size_t remaining)>;

// Runs pagmo's algorithm until the budget is spent. The initial population is the warm
// start's columns (each evaluated by population::push_back, first), then individuals
// drawn uniformly with `rng` up to `population`. Then evolve, again and again while
// budget remains (pagmo may end early: generations done, a tolerance met). An evolve
// that evaluated nothing (its stop test fired on a converged population) is followed by
// a restart: a new algorithm, the champion and `population` - 1 fresh individuals.
// Seeds come from `rng`, so the run is a pure function of (objective, budget, warm
// start, rng state).
void search_with_pagmo(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng, int population,
                       const MakeAlgorithm& make);

// Generations of `per_generation` evaluations that cover `remaining` (at least one).
unsigned generations_for(std::size_t remaining, std::size_t per_generation);

}  // namespace swarmbench
