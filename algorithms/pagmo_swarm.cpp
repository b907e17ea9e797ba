// pagmo2's swarm algorithms: pso, pso_gen, gaco, bee_colony, gwo.
#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>

#include "algorithms/pagmo_roster.hpp"
#include "algorithms/pagmo_searcher.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

enum class Topology { gbest, lbest, von_neumann, adaptive_random };  // pagmo's neighb_type 1-4

// pso moves one particle at a time; pso_gen (generational) moves the swarm, then
// evaluates it (pagmo would batch that through a bfe, which we never set).
template <bool generational>
struct PsoSettings {
  static constexpr int min_population = 2;
  std::string name = generational ? "pagmo-pso_gen" : "pagmo-pso";
  int population = 20;
  double omega = 0.7298;
  double eta1 = 2.05;
  double eta2 = 2.05;
  double max_vel = 0.1;  // tuned (pagmo-sweep; BENCHMARKS.md): pagmo's default 0.5
  int variant = 5;
  Topology neighb_type = Topology::lbest;
  int neighb_param = 4;
  bool memory = false;

  static const ParamDeclaration<PsoSettings>& params() {
    using S = PsoSettings;
    static const auto d = pagmo_params<S>()
        .real("omega", &S::omega, Range::closed(0, 1), "inertia weight, or the constriction factor (variant 5)")
        .real("eta1", &S::eta1, Range::closed(0, 4), "cognitive coefficient (toward the particle's best)")
        .real("eta2", &S::eta2, Range::closed(0, 4), "social coefficient (toward the neighbourhood's best)")
        .real("max_vel", &S::max_vel, Range::open_closed(0, 1), "velocity clamp, times the box width")
        .integer("variant", &S::variant, Range::closed(1, 6),
                 "1-4 inertia weight (their random factors differ), 5 constriction, 6 FIPS")
        .choice("neighb_type", &S::neighb_type, {"gbest", "lbest", "von-neumann", "adaptive-random"},
                "swarm topology, by name (pagmo numbers them 1-4 in this order)")
        .integer("neighb_param", &S::neighb_param, Range::closed(1, 10000),
                 "lbest: neighbours in the ring (2 to 2 population + 1); adaptive-random: most informed")
        .flag("memory", &S::memory, "keep velocities and memories between the evolves of one call");
    return d;
  }
  // pagmo's lbest ring reads outside the swarm for a radius neighb_param / 2 of 0 or
  // beyond the swarm (it crashed with 1, and with 2 population + 2).
  void check() const {
    require(neighb_type != Topology::lbest || (neighb_param >= 2 && neighb_param <= 2 * population + 1),
            name + ".neighb_param", neighb_param,
            fmt::format("[2, {}] with neighb_type lbest and population {}", 2 * population + 1, population));
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    const unsigned gen = generations_for(remaining, population);
    const auto type = static_cast<unsigned>(neighb_type) + 1;
    if constexpr (generational) {
      return pagmo::algorithm{
          pagmo::pso_gen(gen, omega, eta1, eta2, max_vel, variant, type, neighb_param, memory, seed)};
    } else {
      return pagmo::algorithm{pagmo::pso(gen, omega, eta1, eta2, max_vel, variant, type, neighb_param, memory, seed)};
    }
  }
};

// gaco's q and threshold are not parameters: with pagmo's default threshold 1, q is set to
// 0.01 at the first generation, and a threshold must not exceed the generations, which
// the budget decides. Its stopping counters (impstop, evalstop) keep pagmo's 100000.
struct GacoSettings {
  static constexpr int min_population = 2;
  std::string name = "pagmo-gaco";
  int population = 20;
  int ker = 63;
  double acc = 0.01;
  int n_gen_mark = 7;
  double focus = 0.0;
  bool memory = false;

  static const ParamDeclaration<GacoSettings>& params() {
    using S = GacoSettings;
    static const auto d = pagmo_params<S>()
        .integer("ker", &S::ker, Range::closed(2, 10000), "solution archive (kernels), at most the population")
        .real("acc", &S::acc, Range::closed(0, 1e6), "least penalty difference between archived solutions")
        .integer("n_gen_mark", &S::n_gen_mark, Range::closed(1, 10000), "convergence speed of the standard deviations")
        .real("focus", &S::focus, Range::closed(0, 1e6), "greediness around the best solutions")
        .flag("memory", &S::memory, "keep the archive between the evolves of one call");
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    const auto kernels = static_cast<unsigned>(std::min(ker, population));  // pagmo refuses more
    return pagmo::algorithm{pagmo::gaco(generations_for(remaining, population), kernels, 1.0, 0.0, acc, 1U,
                                        n_gen_mark, 100000U, 100000U, focus, memory, seed)};
  }
};

struct BeeColonySettings {
  static constexpr int min_population = 2;
  std::string name = "pagmo-bee_colony";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  int limit = 50;  // tuned: pagmo's default 20

  static const ParamDeclaration<BeeColonySettings>& params() {
    static const auto d = pagmo_params<BeeColonySettings>().integer(
        "limit", &BeeColonySettings::limit, Range::closed(1, 10000), "trials before a source is abandoned (a scout)");
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    const auto per_generation = 2 * static_cast<std::size_t>(population);  // employed and onlooker bees
    return pagmo::algorithm{pagmo::bee_colony(generations_for(remaining, per_generation), limit, seed)};
  }
};

struct GwoSettings {
  static constexpr int min_population = 3;
  std::string name = "pagmo-gwo";
  int population = 3;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before

  static const ParamDeclaration<GwoSettings>& params() {
    static const auto d = pagmo_params<GwoSettings>();
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::gwo(generations_for(remaining, population), seed)};
  }
};

}  // namespace

std::vector<AlgorithmInfo> pagmo_swarm_family() {
  return {
      pagmo_info<PsoSettings<false>>("particle swarm (canonical constriction variant 5, lbest ring of 4), one particle at a time"),
      pagmo_info<PsoSettings<true>>("generational particle swarm: the whole swarm moves, then is evaluated"),
      pagmo_info<GacoSettings>("extended ant colony optimization (Schlueter et al.), kernel archive, oracle penalty"),
      pagmo_info<BeeColonySettings>("artificial bee colony (Karaboga and Basturk)"),
      pagmo_info<GwoSettings>("grey wolf optimizer (Mirjalili et al.), its coefficient a falling from 2 to 0 over the budget"),
  };
}

}  // namespace swarmbench
