#pragma once
// The text tables of `swarmbench table`: the mean over stored runs of every (condition,
// variant), from the per-cell totals of analysis/cell_means.hpp, and Table 1 beside the
// paper's published values.
#include <ostream>
#include <string>
#include <vector>

#include "analysis/cell_means.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

struct ResultsTable {
  std::string experiment;
  int runs_per_cell = 0;  // the spec's k
  struct Row {
    std::string label;
    int problem = 0;
    int robots = 0;
    int obstacles = 0;
  };
  std::vector<Row> rows;               // conditions
  std::vector<std::string> variants;   // labels
  std::vector<std::vector<RunTotals>> cells;  // [row][variant]
  std::size_t failed = 0;                // tasks that failed (not in any cell)
};

// Every condition of `runs` a row, every variant a column.
ResultsTable results_table(const RunSet& runs);
// The same from a database's stored runs (load_runs_or_layout).
ResultsTable load_results_table(sql::Database& db);

// A condition's label without its "problem=N" part ("all problems" when nothing is
// left): the group of conditions that differ only in the paper problem.
std::string label_without_problem(const std::string& label);

// The table with conditions that differ only in the paper problem merged into one row
// ("problem=7 screen_cost=0" and "problem=8 screen_cost=0" pool as "screen_cost=0"):
// means over all their runs, costs per step over all their steps.
ResultsTable pool_over_problems(const ResultsTable& table);

// Every condition and variant: ATPD, AUTD, success, collisions, and per planning step
// the evaluations, screen calls and CPU time.
void print_results_table(const ResultsTable& table, std::ostream& out);

// True when the conditions are the paper's problems 1..25, in order, and the variants
// include hbmo-tabu, aco and pso.
bool is_table1(const std::vector<int>& problems, const std::vector<std::string>& variants);
bool is_table1(const ResultsTable& table);
// ATPD and AUTD of hbmo-tabu, aco and pso per problem beside the paper's Table 1, with
// the averages and how often each algorithm is lowest, ours and the paper's.
void print_table1_comparison(const ResultsTable& table, std::ostream& out);

}  // namespace swarmbench
