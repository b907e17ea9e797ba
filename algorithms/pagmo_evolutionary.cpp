// pagmo2's evolution strategies and evolutionary algorithms: cmaes, xnes, sga, sea, ihs.
#include <array>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>

#include "algorithms/pagmo_roster.hpp"
#include "algorithms/pagmo_searcher.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

constexpr const char* es_ftol_meaning = "stop when best and worst fitness differ by less (then restart)";
constexpr const char* es_xtol_meaning = "stop when the sampling step is shorter (then restart)";
constexpr const char* es_memory_meaning = "keep the adapted distribution between the evolves of one call";
template <std::size_t n>
std::vector<std::string> names(const std::array<const char*, n>& a) {
  return {a.begin(), a.end()};
}
// Our Evaluator refuses candidates outside the box: pagmo's force_bounds clips them.
constexpr bool force_bounds = true;

// cmaes's learning rates cc, cs, c1 and cmu stay automatic (-1, pagmo's default): they
// depend on the dimension, so no one range of fixed values stands for them.
struct CmaesSettings {
  static constexpr int min_population = 5;
  std::string name = "pagmo-cmaes";
  int population = 20;
  double sigma0 = 0.5;
  double ftol = 1e-6;
  double xtol = 1e-6;
  bool memory = false;

  static const ParamDeclaration<CmaesSettings>& params() {
    static const auto d = pagmo_params<CmaesSettings>()
        .real("sigma0", &CmaesSettings::sigma0, Range::open_closed(0, 1), "initial step size, times the box width")
        .real("ftol", &CmaesSettings::ftol, pagmo_tolerance, es_ftol_meaning)
        .real("xtol", &CmaesSettings::xtol, pagmo_tolerance, es_xtol_meaning)
        .flag("memory", &CmaesSettings::memory, es_memory_meaning);
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::cmaes(generations_for(remaining, population), -1, -1, -1, -1, sigma0, ftol, xtol,
                                         memory, force_bounds, seed)};
  }
};

// xnes's eta_sigma and eta_b stay automatic (they depend on the dimension); eta_mu's and
// sigma0's automatic values are the defaults below.
struct XnesSettings {
  static constexpr int min_population = 5;
  std::string name = "pagmo-xnes";
  int population = 20;   // tuned (pagmo-sweep; BENCHMARKS.md): 40 under world rules 2
  double eta_mu = 1.0;
  double sigma0 = 0.05;  // tuned: 0.5 (pagmo's), then 0.1 under world rules 2
  double ftol = 1e-6;
  double xtol = 1e-6;
  bool memory = false;

  static const ParamDeclaration<XnesSettings>& params() {
    static const auto d = pagmo_params<XnesSettings>()
        .real("eta_mu", &XnesSettings::eta_mu, Range::open_closed(0, 1), "learning rate of the mean")
        .real("sigma0", &XnesSettings::sigma0, Range::open_closed(0, 1), "initial search width, times the box width")
        .real("ftol", &XnesSettings::ftol, pagmo_tolerance, es_ftol_meaning)
        .real("xtol", &XnesSettings::xtol, pagmo_tolerance, es_xtol_meaning)
        .flag("memory", &XnesSettings::memory, es_memory_meaning);
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::xnes(generations_for(remaining, population), eta_mu, -1, -1, sigma0, ftol, xtol,
                                        memory, force_bounds, seed)};
  }
};

// pagmo's param_m is the polynomial mutation's distribution index in [1, 100], or the
// gaussian (uniform) mutation's width in [0, 1]: two parameters here, one range each.
struct SgaSettings {
  static constexpr int min_population = 2;
  static constexpr std::array<const char*, 4> crossovers{"exponential", "binomial", "single", "sbx"};
  static constexpr std::array<const char*, 3> mutations{"polynomial", "gaussian", "uniform"};
  static constexpr std::array<const char*, 2> selections{"tournament", "truncated"};
  std::string name = "pagmo-sga";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  double cr = 0.9;
  double eta_c = 1.0;
  double m = 0.2;  // tuned: pagmo's default 0.02
  double eta_m = 1.0;
  double width_m = 1.0;
  int param_s = 2;
  int crossover = 0;
  int mutation = 0;
  int selection = 0;

  static const ParamDeclaration<SgaSettings>& params() {
    static const auto d = pagmo_params<SgaSettings>()
        .real("cr", &SgaSettings::cr, Range::closed(0, 1), "crossover probability")
        .real("eta_c", &SgaSettings::eta_c, Range::closed(1, 100), "distribution index of the sbx crossover")
        .real("m", &SgaSettings::m, Range::closed(0, 1), "mutation probability, per gene")
        .real("eta_m", &SgaSettings::eta_m, Range::closed(1, 100), "distribution index of the polynomial mutation")
        .real("width_m", &SgaSettings::width_m, Range::closed(0, 1), "gaussian or uniform mutation width, times the box")
        .integer("param_s", &SgaSettings::param_s, Range::closed(1, 10000),
                 "tournament size, or the best kept by truncation (<= population)")
        .choice("crossover", &SgaSettings::crossover, names(crossovers), "crossover operator")
        .choice("mutation", &SgaSettings::mutation, names(mutations), "mutation operator")
        .choice("selection", &SgaSettings::selection, names(selections), "selection operator");
    return d;
  }
  void check() const {
    require(param_s <= population, name + ".param_s", param_s, fmt::format("[1, {}] (the population)", population));
    require(crossover != 3 || population % 2 == 0, name + ".population", population, "an even number with sbx");
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    const auto i = [](int choice) { return static_cast<std::size_t>(choice); };
    return pagmo::algorithm{pagmo::sga(generations_for(remaining, population), cr, eta_c, m,
                                       mutation == 0 ? eta_m : width_m, param_s, crossovers[i(crossover)],
                                       mutations[i(mutation)], selections[i(selection)], seed)};
  }
};

struct SeaSettings {
  static constexpr int min_population = 1;
  std::string name = "pagmo-sea";
  int population = 20;  // tuned (pagmo-sweep; BENCHMARKS.md): 40 under world rules 2

  static const ParamDeclaration<SeaSettings>& params() {
    static const auto d = pagmo_params<SeaSettings>();
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::sea(generations_for(remaining, 1), seed)};
  }
};

struct IhsSettings {
  static constexpr int min_population = 1;
  std::string name = "pagmo-ihs";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  double phmcr = 0.85;
  double ppar_min = 0.35;
  double ppar_max = 0.99;
  double bw_min = 1e-5;
  double bw_max = 0.1;  // tuned under world rules 3: 1 before

  static const ParamDeclaration<IhsSettings>& params() {
    static const auto d = pagmo_params<IhsSettings>()
        .real("phmcr", &IhsSettings::phmcr, Range::closed(0, 1), "probability of taking a gene from the memory")
        .real("ppar_min", &IhsSettings::ppar_min, Range::closed(0, 1), "pitch adjustment rate at the start")
        .real("ppar_max", &IhsSettings::ppar_max, Range::closed(0, 1), "pitch adjustment rate at the end")
        .real("bw_min", &IhsSettings::bw_min, Range::open_closed(0, 1), "bandwidth at the end, times the box")
        .real("bw_max", &IhsSettings::bw_max, Range::open_closed(0, 1), "bandwidth at the start, times the box");
    return d;
  }
  void check() const {
    require(ppar_min <= ppar_max, name + ".ppar_max", ppar_max, fmt::format("[{}, 1] (>= ppar_min)", ppar_min));
    require(bw_min <= bw_max, name + ".bw_max", bw_max, fmt::format("[{}, 1] (>= bw_min)", bw_min));
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{
        pagmo::ihs(generations_for(remaining, 1), phmcr, ppar_min, ppar_max, bw_min, bw_max, seed)};
  }
};

}  // namespace

std::vector<AlgorithmInfo> pagmo_evolutionary_family() {
  return {
      pagmo_info<CmaesSettings>("CMA-ES (Hansen), bounds enforced by clipping the samples"),
      pagmo_info<XnesSettings>("exponential natural evolution strategy, bounds enforced by clipping"),
      pagmo_info<SgaSettings>("simple genetic algorithm: selection, crossover, mutation, elitist reinsertion"),
      pagmo_info<SeaSettings>("(N+1)-EA: one mutant of the best per generation replaces the worst"),
      pagmo_info<IhsSettings>("improved harmony search: one new harmony per generation"),
  };
}

}  // namespace swarmbench
