#pragma once
// Tables made from a results database alone: the mean over stored runs of every
// (condition, variant), and Table 1 beside the paper's published values.
#include <ostream>
#include <string>
#include <vector>

#include "experiments/sqlite.hpp"

namespace swarmbench {

struct Cell {
  int runs = 0;
  double atpd = 0.0;  // mean TPD over runs
  double autd = 0.0;  // mean AUTD over runs
  double success = 0.0;     // share of runs with every goal captured
  double collisions = 0.0;  // mean robot-obstacle + robot-robot collisions
};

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
  std::vector<std::vector<Cell>> cells;  // [row][variant]
};

ResultsTable load_results_table(sql::Database& db);

// Every condition and variant: ATPD, AUTD, success and collisions.
void print_results_table(const ResultsTable& table, std::ostream& out);

// True when the table has the paper's problems 1..25 and hbmo-tabu, aco and pso.
bool is_table1(const ResultsTable& table);
// ATPD and AUTD of hbmo-tabu, aco and pso per problem beside the paper's Table 1, with
// the averages and how often each algorithm is lowest, ours and the paper's.
void print_table1_comparison(const ResultsTable& table, std::ostream& out);

}  // namespace swarmbench
