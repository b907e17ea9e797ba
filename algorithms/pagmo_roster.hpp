#pragma once
// pagmo2's single-objective, box-bounded algorithms as searchers named pagmo-NAME.
//
// Each is pagmo's own code (Debian's libpagmo-dev) run through our Evaluator
// (pagmo_problem.hpp): every fitness is one metered evaluation, the warm start is
// evaluated first, then uniform individuals drawn with our Rng fill the population, and
// pagmo's seeds come from our Rng. No tabu screen. The population default is 20 (it
// must fit the smallest per-call budget, 80); every other default is pagmo's.
//
// Generations are sized so that the budget R left after the initial population, not
// pagmo, ends the run (N = population, d = dimension):
//   de, sade, de1220, cmaes, xnes, pso, pso_gen, gaco, sga, gwo   gen = ceil(R / N)
//   bee_colony (employed + onlooker bees)                         gen = ceil(R / 2N)
//   sea, ihs (one new individual per generation)                  gen = R
//   simulated_annealing (bin_size * n_range_adj * d per level)    n_T_adj = ceil(R / (bin_size n_range_adj d))
//   compass_search                                                max_fevals = R
// The schedules that depend on the generation count (ihs's pitch and bandwidth, gwo's
// a, simulated annealing's cooling) thus span the budget. When pagmo ends early (a
// tolerance met, compass search's range below stop_range) it evolves the population
// again until the budget is spent; an evolve that evaluates nothing (cmaes and xnes test
// their tolerances before sampling) restarts from the champion with fresh individuals.
#include <vector>

#include "algorithms/registry.hpp"

namespace swarmbench {

// Every pagmo-* algorithm, family by family; registry.cpp ships them.
std::vector<AlgorithmInfo> pagmo_roster();

// The families, one file each; pagmo_roster() joins them.
std::vector<AlgorithmInfo> pagmo_de_family();            // pagmo_de.cpp: sade, de, de1220
std::vector<AlgorithmInfo> pagmo_evolutionary_family();  // pagmo_evolutionary.cpp: cmaes, xnes, sga, sea, ihs
std::vector<AlgorithmInfo> pagmo_swarm_family();         // pagmo_swarm.cpp: pso, pso_gen, gaco, bee_colony, gwo
std::vector<AlgorithmInfo> pagmo_local_family();         // pagmo_local.cpp: simulated_annealing, compass_search

}  // namespace swarmbench
