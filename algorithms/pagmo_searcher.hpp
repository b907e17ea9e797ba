#pragma once
// One Optimizer for every pagmo2 algorithm, over that algorithm's settings struct S.
//
// S holds `name`, `population` and pagmo's parameters (member initializers: the
// defaults), and provides
//   static constexpr int min_population;              // pagmo's minimum
//   static const ParamDeclaration<S>& params();       // the one declaration
//   pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int dimension) const;
//   void check() const;                               // optional: relations, throws Error
// algorithm() sizes pagmo's generations so that `remaining` evaluations, not pagmo, end
// the run (pagmo_roster.hpp lists the mapping). Relations between parameters that pagmo
// refuses (or mishandles) are checked by check() when the optimizer is built.
#include <cstddef>
#include <string>
#include <utility>

#include "algorithms/pagmo_problem.hpp"
#include "algorithms/params.hpp"
#include "algorithms/registry.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

template <class S>
class PagmoSearcher final : public Optimizer {
 public:
  explicit PagmoSearcher(S settings) : s_(std::move(settings)) {
    if constexpr (requires { s_.check(); }) s_.check();
  }
  std::string name() const override { return s_.name; }
  void minimize(Evaluator& ev, const Eigen::MatrixXd& warm_start, Rng& rng) override {
    const int d = ev.dimension();
    search_with_pagmo(ev, warm_start, rng, s_.population,
                      [this, d](unsigned seed, std::size_t remaining) { return s_.algorithm(seed, remaining, d); });
  }
  void check_budget(std::size_t budget) const override {
    require_within_budget(s_.name, "population", s_.population, S::min_population, budget);
  }
  ParamValues parameters() const override { return S::params().read(s_); }

 private:
  S s_;
};

// The population parameter every pagmo searcher declares first.
template <class S>
ParamDeclaration<S> pagmo_params() {
  return ParamDeclaration<S>().integer("population", &S::population, Range::closed(S::min_population, 10000),
                                       "individuals in pagmo's population (<= the per-call budget)");
}

// pagmo's tolerances (ftol, xtol) accept any value; these are the ones that make sense.
inline constexpr Range pagmo_tolerance = Range::closed(0, 1e6);

// The registration of pagmo's algorithm with settings S, named S{}.name.
template <class S>
AlgorithmInfo pagmo_info(const std::string& description) {
  return searcher<PagmoSearcher<S>>(S{}.name, description + "; pagmo2's own code on our Evaluator, no tabu screen",
                                    S::params());
}

}  // namespace swarmbench
