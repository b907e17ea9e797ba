#include "algorithms/pagmo_problem.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "algorithms/sampling.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

// Thrown by EvaluatorProblem::fitness when the budget is spent; not a std::exception, so
// no catch in pagmo can take it for an error of its own.
struct BudgetSpent {};

pagmo::vector_double to_pagmo(const Eigen::Ref<const Eigen::VectorXd>& x) { return {x.begin(), x.end()}; }

unsigned next_seed(Rng& rng) { return static_cast<unsigned>(rng.next_u64() >> 32U); }

}  // namespace

pagmo::vector_double EvaluatorProblem::fitness(const pagmo::vector_double& x) const {
  const Eigen::VectorXd candidate = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  double value = 0.0;
  if (!ev_->evaluate(candidate, value)) throw BudgetSpent{};
  return {value};
}

std::pair<pagmo::vector_double, pagmo::vector_double> EvaluatorProblem::get_bounds() const {
  return {to_pagmo(ev_->lower()), to_pagmo(ev_->upper())};
}

void search_with_pagmo(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng, int population,
                       const MakeAlgorithm& make) {
  const auto size = static_cast<std::size_t>(population);
  Eigen::VectorXd x(ev.dimension());
  const auto draw = [&] {
    uniform_in_box(rng, ev.lower(), ev.upper(), x);
    return to_pagmo(x);
  };
  try {
    pagmo::population pop{pagmo::problem{EvaluatorProblem{&ev}}, 0U, next_seed(rng)};
    for (Eigen::Index j = 0; j < warm_start.cols(); ++j) pop.push_back(to_pagmo(warm_start.col(j)));
    while (pop.size() < size) pop.push_back(draw());
    pagmo::algorithm algorithm = make(next_seed(rng), ev.remaining());
    bool restarted = false;
    while (ev.remaining() > 0) {
      const std::size_t before = ev.used();
      pop = algorithm.evolve(pop);
      if (ev.used() > before) {
        restarted = false;
        continue;
      }
      // Nothing evaluated: a stop test fired before the first evaluation. Restart.
      if (restarted && pop.size() == 1) throw std::logic_error("pagmo's evolve evaluated nothing, even after a restart");
      restarted = true;
      algorithm = make(next_seed(rng), ev.remaining());
      const auto best = pop.best_idx();
      for (std::size_t i = 0; i < pop.size(); ++i) {
        if (i != best) pop.set_x(i, draw());
      }
    }
  } catch (const BudgetSpent&) {
    // The budget ended the run; the Evaluator holds the best point.
  }
}

unsigned generations_for(std::size_t remaining, std::size_t per_generation) {
  const std::size_t per = std::max<std::size_t>(per_generation, 1);
  const std::size_t g = (remaining + per - 1) / per;
  return static_cast<unsigned>(std::clamp<std::size_t>(g, 1, std::numeric_limits<unsigned>::max()));
}

}  // namespace swarmbench
