#pragma once
// Ranking the settings of a tuning sweep, from a results database alone.
//
// For every condition and metric (ATPD, AUTD), the variants are ranked by their mean
// over runs (analysis/cell_means.hpp; 1 = lowest; ties share the mean rank). A variant's score is its mean rank
// over all (condition, metric) pairs, so each problem counts equally whatever its
// scale. The same rule ranks every algorithm's sweep (BENCHMARKS.md, "Tuning parity").
#include <ostream>
#include <string>
#include <vector>

#include "experiments/sqlite.hpp"

namespace swarmbench {

struct TunedVariant {
  std::string label;
  std::string algorithm;
  std::string params_json;
  bool is_default = false;  // every parameter at the registry's current default
  double score = 0.0;       // mean rank
  double atpd = 0.0;        // mean over conditions of the mean over runs
  double autd = 0.0;
  int runs = 0;
};

// The algorithms a database's variants belong to, in the order the spec names them.
std::vector<std::string> swept_algorithms(sql::Database& db);
// Best first, among the variants of `algorithm` (every variant when empty), so a sweep of
// several algorithms ranks each among its own. Throws Error when one of them has no
// stored run.
std::vector<TunedVariant> rank_sweep_settings(sql::Database& db, const std::string& algorithm = "");
// The ranking as a text table: the first `top` settings, and the defaults wherever they are.
void print_ranking(const std::vector<TunedVariant>& ranking, std::size_t top, std::ostream& out);

}  // namespace swarmbench
