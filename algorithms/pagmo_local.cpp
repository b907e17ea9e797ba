// pagmo2's single-point searches: simulated_annealing and compass_search. Each starts
// from the best of its population; the population is their initial sample.
#include <algorithm>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>

#include "algorithms/pagmo_roster.hpp"
#include "algorithms/pagmo_searcher.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

// n_T_adj, the number of temperature levels, is not a parameter: it is sized so that the
// cooling from Ts to Tf spans the budget.
struct AnnealingSettings {
  static constexpr int min_population = 1;
  std::string name = "pagmo-simulated_annealing";
  int population = 20;  // tuned (pagmo-sweep; BENCHMARKS.md): 60 under world rules 2
  double Ts = 10.0;
  double Tf = 0.1;
  int n_range_adj = 1;
  int bin_size = 20;
  double start_range = 1.0;

  static const ParamDeclaration<AnnealingSettings>& params() {
    using S = AnnealingSettings;
    static const auto d = pagmo_params<S>()
        .real("Ts", &S::Ts, Range::open_closed(0, 1e6), "starting temperature")
        .real("Tf", &S::Tf, Range::open_closed(0, 1e6), "final temperature (<= Ts)")
        .integer("n_range_adj", &S::n_range_adj, Range::closed(1, 10000), "range adjustments per temperature")
        .integer("bin_size", &S::bin_size, Range::closed(1, 10000), "mutations per range adjustment, per coordinate")
        .real("start_range", &S::start_range, Range::open_closed(0, 1), "initial mutation range, times the box");
    return d;
  }
  void check() const { require(Tf <= Ts, name + ".Tf", Tf, fmt::format("(0, {}] (<= Ts)", Ts)); }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int dimension) const {
    const auto per_level = static_cast<std::size_t>(n_range_adj) * static_cast<std::size_t>(bin_size) *
                           static_cast<std::size_t>(dimension);
    return pagmo::algorithm{pagmo::simulated_annealing(Ts, Tf, generations_for(remaining, per_level), n_range_adj,
                                                       bin_size, start_range, seed)};
  }
};

struct CompassSettings {
  static constexpr int min_population = 1;
  std::string name = "pagmo-compass_search";
  int population = 60;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  double start_range = 0.5;  // tuned: pagmo's default 0.1
  double stop_range = 0.01;
  double reduction_coeff = 0.5;

  static const ParamDeclaration<CompassSettings>& params() {
    using S = CompassSettings;
    static const auto d = pagmo_params<S>()
        .real("start_range", &S::start_range, Range::open_closed(0, 1), "initial step, times the box width")
        .real("stop_range", &S::stop_range, Range::closed_open(0, 1), "stop below this step (then start again)")
        .real("reduction_coeff", &S::reduction_coeff, Range::open(0, 1), "step reduction after a failed poll");
    return d;
  }
  void check() const {
    require(stop_range < start_range, name + ".stop_range", stop_range,
            fmt::format("[0, {}) (< start_range)", start_range));
  }
  pagmo::algorithm algorithm(unsigned /*seed*/, std::size_t remaining, int /*dimension*/) const {
    const auto max_fevals = std::min<std::size_t>(remaining, std::numeric_limits<unsigned>::max());
    return pagmo::algorithm{
        pagmo::compass_search(static_cast<unsigned>(max_fevals), start_range, stop_range, reduction_coeff)};
  }
};

}  // namespace

std::vector<AlgorithmInfo> pagmo_local_family() {
  return {
      pagmo_info<AnnealingSettings>("simulated annealing (Corana et al.), adaptive ranges, cooling over the budget"),
      pagmo_info<CompassSettings>("compass search: poll each coordinate both ways, shrink the step on failure"),
  };
}

}  // namespace swarmbench
