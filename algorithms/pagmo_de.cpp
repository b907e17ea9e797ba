// pagmo2's differential evolution: de, sade (self-adaptive) and de1220.
#include <string>

#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/sade.hpp>

#include "algorithms/pagmo_roster.hpp"
#include "algorithms/pagmo_searcher.hpp"

namespace swarmbench {
namespace {

constexpr const char* de_ftol_meaning = "stop when best and worst fitness differ by less (then evolve again)";
constexpr const char* de_xtol_meaning = "stop when best and worst differ by less in x, L1 (then evolve again)";
constexpr const char* de_memory_meaning = "keep the adapted F and CR between the evolves of one call";

struct DeSettings {
  static constexpr int min_population = 5;
  std::string name = "pagmo-de";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  double F = 0.5;  // tuned: pagmo's default 0.8
  double CR = 0.9;
  int variant = 2;
  double ftol = 1e-6;
  double xtol = 1e-6;

  static const ParamDeclaration<DeSettings>& params() {
    static const auto d = pagmo_params<DeSettings>()
        .real("F", &DeSettings::F, Range::closed(0, 1), "weight of the difference vector")
        .real("CR", &DeSettings::CR, Range::closed(0, 1), "crossover probability")
        .integer("variant", &DeSettings::variant, Range::closed(1, 10),
                 "1 best/1, 2 rand/1, 3 rand-to-best/1, 4 best/2, 5 rand/2 (exp); 6-10 the same (bin)")
        .real("ftol", &DeSettings::ftol, pagmo_tolerance, de_ftol_meaning)
        .real("xtol", &DeSettings::xtol, pagmo_tolerance, de_xtol_meaning);
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::de(generations_for(remaining, population), F, CR, variant, ftol, xtol, seed)};
  }
};

struct SadeSettings {
  static constexpr int min_population = 7;
  std::string name = "pagmo-sade";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  int variant = 7;      // tuned under world rules 3: 2 before
  int variant_adptv = 1;
  double ftol = 1e-6;
  double xtol = 1e-6;
  bool memory = false;

  static const ParamDeclaration<SadeSettings>& params() {
    static const auto d = pagmo_params<SadeSettings>()
        .integer("variant", &SadeSettings::variant, Range::closed(1, 18),
                 "1-10 as pagmo-de's; 11-18 rand/3, best/3, rand-to-current/2, rand-to-best-and-current/2 (exp, bin)")
        .integer("variant_adptv", &SadeSettings::variant_adptv, Range::closed(1, 2),
                 "F and CR self-adaptation: 1 jDE (Brest et al.), 2 iDE (Elsayed et al.)")
        .real("ftol", &SadeSettings::ftol, pagmo_tolerance, de_ftol_meaning)
        .real("xtol", &SadeSettings::xtol, pagmo_tolerance, de_xtol_meaning)
        .flag("memory", &SadeSettings::memory, de_memory_meaning);
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::sade(generations_for(remaining, population), variant, variant_adptv, ftol, xtol,
                                        memory, seed)};
  }
};

struct De1220Settings {
  static constexpr int min_population = 7;
  std::string name = "pagmo-de1220";
  int population = 10;  // tuned (pagmo-sweep; BENCHMARKS.md): 20 before
  int variant_adptv = 1;
  double ftol = 1e-6;
  double xtol = 1e-6;
  bool memory = false;

  static const ParamDeclaration<De1220Settings>& params() {
    static const auto d = pagmo_params<De1220Settings>()
        .integer("variant_adptv", &De1220Settings::variant_adptv, Range::closed(1, 2),
                 "F and CR self-adaptation: 1 jDE (Brest et al.), 2 iDE (Elsayed et al.)")
        .real("ftol", &De1220Settings::ftol, pagmo_tolerance, de_ftol_meaning)
        .real("xtol", &De1220Settings::xtol, pagmo_tolerance, de_xtol_meaning)
        .flag("memory", &De1220Settings::memory, de_memory_meaning);
    return d;
  }
  pagmo::algorithm algorithm(unsigned seed, std::size_t remaining, int /*dimension*/) const {
    return pagmo::algorithm{pagmo::de1220(generations_for(remaining, population),
                                          pagmo::de1220_statics<void>::allowed_variants, variant_adptv, ftol, xtol,
                                          memory, seed)};
  }
};

}  // namespace

std::vector<AlgorithmInfo> pagmo_de_family() {
  return {
      pagmo_info<SadeSettings>("self-adaptive differential evolution (jDE or iDE adaptation of F and CR)"),
      pagmo_info<DeSettings>("differential evolution (Storn and Price), ten mutation variants"),
      pagmo_info<De1220Settings>("self-adaptive DE that also adapts its mutation variant (pagmo's default set)"),
  };
}

}  // namespace swarmbench
