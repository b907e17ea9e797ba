#pragma once
// The report's figures, drawn by gnuplot (Debian's gnuplot-nox) from data files and
// scripts written beside them, so that a user can restyle any figure and redraw it with
// `gnuplot NAME.gp`. Each figure is written as SVG and PNG.
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/run_records.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

struct FigureFile {
  std::string stem;     // "tpd_box"
  std::string caption;
};

// Writes every figure of `runs` into `dir` (db for the per-step UTD curves); returns
// them, and appends every file written to `files`. Throws Error when gnuplot is missing
// or fails, naming the script.
std::vector<FigureFile> draw_figures(const RunSet& runs, sql::Database& db, const std::filesystem::path& dir,
                                     const std::vector<std::filesystem::path>& inputs,
                                     std::vector<std::string>& files);

}  // namespace swarmbench
