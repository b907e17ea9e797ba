#pragma once
// The ranks of the leaderboard (protocol §7.5): Friedman's test over independent units
// (worlds) of every distinct algorithm run of an experiment, each counted once.
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/claims.hpp"

namespace swarmbench {

// Treatments are the (algorithm, group) combinations; one algorithm's combinations whose
// stored runs are identical in every world (the same values at both screen costs for an
// algorithm that ignores the screen) are one treatment. A unit's value of a treatment is
// its mean ln(x + c) over the unit's (world axes, run) blocks; units where a treatment
// did not run are left out.
struct RankTest {
  Metric metric = Metric::atpd;
  std::size_t blocks = 0;               // units where every treatment ran
  std::vector<std::string> treatments;  // "aco", or "hbmo-tabu [screen_cost=1]"
  std::vector<std::size_t> variant;     // per treatment
  std::vector<std::vector<std::string>> groups;  // per treatment: the groups whose runs it stands for
  std::size_t merged = 0;               // combinations counted once with an identical one
  stats::Friedman friedman;             // mean_ranks per treatment (1 = lowest)
  double critical_difference = 0.0;     // Nemenyi, at alpha = 0.05
};
RankTest rank_treatments(const RunSet& runs, Metric metric);

}  // namespace swarmbench
