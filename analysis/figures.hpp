#pragma once
// The report's figures of one experiment (analysis/gnuplot.hpp draws them):
// - the paper's Figure 5: one episode's picture, replayed from the database;
// - per run: TPD by algorithm (box plot), TPD against collisions, UTD(t)/UTD(0) with
//   95% bands, Kaplan-Meier curves of capture times;
// - the paper's Figures 6-11 wherever the experiment varies their axis
//   (analysis/paper_figures.hpp);
// - critical-difference diagrams, and heat maps over a swept parameter grid
//   (analysis/comparison_figures.hpp).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "analysis/gnuplot.hpp"
#include "analysis/ranks.hpp"
#include "analysis/run_records.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

// Writes every figure of `runs` into `dir` (`curves`: load_step_curves of db; db for
// the robots' capture times, the variants' parameters and the replayed episode; `ranks`:
// the experiment's rank tests, for the critical-difference diagrams);
// returns them, and appends every file written to `files` and a line to `warnings` for
// a figure it had to leave out (Figure 5, when the stored run does not replay bit for
// bit here). Throws Error when gnuplot is missing or fails, naming the script.
std::vector<FigureFile> draw_figures(const RunSet& runs, const std::map<long long, StepCurve>& curves,
                                     const std::vector<RankTest>& ranks, sql::Database& db, const std::filesystem::path& dir,
                                     const std::vector<std::filesystem::path>& inputs,
                                     std::vector<std::string>& files, std::vector<std::string>& warnings);

}  // namespace swarmbench
