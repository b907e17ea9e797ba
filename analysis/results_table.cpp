#include "analysis/results_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "analysis/paper_table1.hpp"
#include "analysis/run_records.hpp"

namespace swarmbench {

std::string label_without_problem(const std::string& label) {
  return label_without(label, {"problem="}, "all problems");
}

ResultsTable results_table(const RunSet& s) {
  ResultsTable t;
  t.experiment = s.experiment;
  t.runs_per_cell = s.runs_per_cell;
  for (const ConditionInfo& c : s.conditions) t.rows.push_back({c.label, c.problem, c.robots, c.obstacles});
  t.variants = s.variants;
  t.failed = s.failures.size();
  for (const std::vector<CellRuns>& row : cells_of(s)) {
    t.cells.emplace_back();
    for (const CellRuns& c : row) t.cells.back().push_back(c.totals);
  }
  return t;
}

ResultsTable load_results_table(sql::Database& db) { return results_table(load_runs_or_layout(db)); }

ResultsTable pool_over_problems(const ResultsTable& t) {
  ResultsTable out;
  out.experiment = t.experiment;
  out.runs_per_cell = t.runs_per_cell;
  out.failed = t.failed;
  out.variants = t.variants;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string label = label_without_problem(t.rows[i].label);
    auto row = std::find_if(out.rows.begin(), out.rows.end(), [&](const auto& r) { return r.label == label; });
    if (row == out.rows.end()) {
      out.rows.push_back({label, 0, t.rows[i].robots, t.rows[i].obstacles});
      out.cells.emplace_back(t.variants.size());
      row = out.rows.end() - 1;
    }
    auto& cells = out.cells[static_cast<std::size_t>(row - out.rows.begin())];
    for (std::size_t j = 0; j < t.variants.size(); ++j) cells[j].add(t.cells[i][j]);
  }
  return out;
}

namespace {

// A mean or a cost of the cell, or "-" for a cell with no run.
std::string cell_number(const RunTotals& c, double v) { return c.runs > 0 ? fmt::format("{:.2f}", v) : "-"; }

}  // namespace

void print_results_table(const ResultsTable& t, std::ostream& out) {
  fmt::print(out,
             "{}: mean over runs (k = {} per condition); ATPD, AUTD, success rate, collisions per run; per planning "
             "step: evaluations of F, tabu-screen calls, thread CPU time\n",
             t.experiment, t.runs_per_cell);
  std::size_t label_width = 9;
  for (const auto& r : t.rows) label_width = std::max(label_width, r.label.size());
  std::size_t variant_width = 9;
  for (const auto& v : t.variants) variant_width = std::max(variant_width, v.size());
  fmt::print(out, "{:<{}}  {:<{}} {:>5} {:>10} {:>10} {:>8} {:>10} {:>8} {:>8} {:>8}\n", "condition", label_width,
             "algorithm", variant_width, "runs", "ATPD", "AUTD", "success", "collisions", "evals", "screens", "cpu ms");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (std::size_t j = 0; j < t.variants.size(); ++j) {
      const RunTotals& c = t.cells[i][j];
      fmt::print(out, "{:<{}}  {:<{}} {:>5} {:>10} {:>10} {:>8} {:>10} {:>8} {:>8} {:>8}\n",
                 j == 0 ? t.rows[i].label : "", label_width, t.variants[j], variant_width, c.runs,
                 cell_number(c, c.mean(c.tpd)), cell_number(c, c.mean(c.autd)),
                 c.runs > 0 ? fmt::format("{:.0f}%", 100 * c.mean(c.success)) : "-", cell_number(c, c.mean(c.collisions)),
                 cell_number(c, c.per_step(c.evaluations)), cell_number(c, c.per_step(c.screens)),
                 c.runs > 0 ? fmt::format("{:.3f}", 1e3 * c.per_step(c.cpu_seconds)) : "-");
    }
  }
  if (t.failed > 0) {
    fmt::print(out, "{} tasks failed and are in no cell; `swarmbench report` lists them, and rerunning retries them\n",
               t.failed);
  }
}

bool is_table1(const std::vector<int>& problems, const std::vector<std::string>& variants) {
  if (problems.size() != 25) return false;
  for (std::size_t i = 0; i < 25; ++i) {
    if (problems[i] != static_cast<int>(i) + 1) return false;
  }
  for (const char* a : paper_algorithms) {
    if (std::find(variants.begin(), variants.end(), a) == variants.end()) return false;
  }
  return true;
}

bool is_table1(const ResultsTable& t) {
  std::vector<int> problems;
  for (const auto& row : t.rows) problems.push_back(row.problem);
  return is_table1(problems, t.variants);
}

namespace {

void print_table1_header(const ResultsTable& t, std::ostream& out) {
  fmt::print(out, "Table 1, ours (mean over k = {} runs) beside the paper's; lowest of each triple marked *\n",
             t.runs_per_cell);
  fmt::print(out, "{:>7} {:>3} {:>3} | {:^29} | {:^29} | {:^29} | {:^29}\n", "", "", "", "ATPD ours", "ATPD paper",
             "AUTD ours", "AUTD paper");
  fmt::print(out, "{:>7} {:>3} {:>3} |", "problem", "m", "n");
  for (int block = 0; block < 4; ++block) fmt::print(out, " {:>9}{:>10}{:>10} |", "hbmo-tabu", "aco", "pso");
  fmt::print(out, "\n");
}

}  // namespace

void print_table1_comparison(const ResultsTable& t, std::ostream& out) {
  std::array<std::size_t, 3> col{};
  for (std::size_t a = 0; a < 3; ++a) {
    col[a] = static_cast<std::size_t>(std::find(t.variants.begin(), t.variants.end(), paper_algorithms[a]) -
                                      t.variants.begin());
  }
  const auto& paper = paper_table1();
  print_table1_header(t, out);
  std::array<std::array<double, 3>, 4> sums{};
  std::array<std::array<int, 3>, 4> lowest{};
  int complete = 0;
  for (std::size_t p = 0; p < 25; ++p) {
    std::array<std::array<double, 3>, 4> v{};
    bool have = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const RunTotals& c = t.cells[p][col[a]];
      have = have && c.runs > 0;
      v[0][a] = c.mean(c.tpd);
      v[1][a] = paper[p].atpd[a];
      v[2][a] = c.mean(c.autd);
      v[3][a] = paper[p].autd[a];
    }
    fmt::print(out, "{:>7} {:>3} {:>3} |", p + 1, t.rows[p].obstacles, t.rows[p].robots);
    for (std::size_t b = 0; b < 4; ++b) {
      const bool ours = b % 2 == 0;
      const auto best = static_cast<std::size_t>(std::min_element(v[b].begin(), v[b].end()) - v[b].begin());
      for (std::size_t a = 0; a < 3; ++a) {
        const std::string s = ours && !have ? "-" : fmt::format("{:.2f}{}", v[b][a], a == best ? "*" : " ");
        fmt::print(out, "{:>10}", s);
      }
      fmt::print(out, " |");
      if (have || !ours) {
        for (std::size_t a = 0; a < 3; ++a) sums[b][a] += v[b][a];
        lowest[b][best] += 1;
      }
    }
    complete += have ? 1 : 0;
    fmt::print(out, "\n");
  }
  fmt::print(out, "{:>15} |", "average");
  for (std::size_t b = 0; b < 4; ++b) {
    const double n = b % 2 == 0 ? complete : 25;
    for (std::size_t a = 0; a < 3; ++a) fmt::print(out, "{:>10}", n > 0 ? fmt::format("{:.2f} ", sums[b][a] / n) : "- ");
    fmt::print(out, " |");
  }
  fmt::print(out, "\n{:>15} |", "lowest in");
  for (std::size_t b = 0; b < 4; ++b) {
    for (std::size_t a = 0; a < 3; ++a) fmt::print(out, "{:>10}", fmt::format("{} ", lowest[b][a]));
    fmt::print(out, " |");
  }
  fmt::print(out, "\n");
  if (complete < 25) fmt::print(out, "({} of 25 problems have all three algorithms' runs; averages are over those)\n", complete);
  fmt::print(out,
             "Claims C1/C2 (hbmo-tabu lowest ATPD / AUTD): ours in {} and {} of {} problems, the paper's in {} and {} "
             "of 25.\nThese are means only; `swarmbench report DB -o DIR` gives each claim a verdict with its test, "
             "p-value and effect size.\n",
             lowest[0][0], lowest[2][0], complete, lowest[1][0], lowest[3][0]);
}

}  // namespace swarmbench
