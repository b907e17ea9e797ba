#pragma once
// Figures that compare algorithms or settings as wholes:
// - a critical-difference diagram per metric (ATPD, AUTD): the Friedman mean ranks on a
//   line, with a bar joining the algorithms whose mean ranks differ by less than
//   Nemenyi's critical difference (Demsar 2006);
// - for a sweep (an algorithm run with several settings), heat maps of mean ATPD and
//   AUTD over the grid of its first two swept parameters, one map per value of the
//   others, the best setting marked and given with its 95% bootstrap interval; a sweep
//   over a single parameter is a line with error bars.
#include <vector>

#include "analysis/gnuplot.hpp"
#include "analysis/ranks.hpp"
#include "analysis/run_records.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

// A diagram per rank test of 2 or more treatments (`ranks`: rank_treatments' results).
std::vector<Figure> critical_difference_diagrams(const std::vector<RankTest>& ranks, const FigureWriter& w);
// The heat maps of every algorithm run with 3 or more settings (from db's variant_params).
std::vector<Figure> sweep_heat_maps(const RunSet& s, sql::Database& db, const FigureWriter& w);

}  // namespace swarmbench
