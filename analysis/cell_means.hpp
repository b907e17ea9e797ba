#pragma once
// The one aggregation of stored runs into per-cell means, shared by `swarmbench table`,
// `swarmbench tune` and the report's summary, so that a per-cell mean is computed one
// way: a cell is one (condition, variant); its totals are sums over its runs, added in
// task order; a mean is a total over the cell's run count, a cost per step a total over
// its steps. Pooling cells adds their totals.
#include <cstddef>
#include <vector>

#include "analysis/run_records.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

struct RunTotals {
  int runs = 0;
  double tpd = 0.0;
  double tpd_per_robot = 0.0;  // TPD / n (0 for a run with no robots)
  double autd = 0.0;
  double success = 0.0;  // runs with every goal captured
  double box_blocked = 0.0;
  double box_swept = 0.0;
  double robot_collisions = 0.0;
  double wall = 0.0;
  double collisions = 0.0;          // of every kind: boxes, robots, walls
  double capture_time = 0.0;        // the team's last capture, censored at H
  double robot_capture_time = 0.0;  // the mean robot's capture step, censored at H
  double move_per_v = 0.0;
  double tpd_below_ideal = 0.0;
  double steps = 0.0;
  double evaluations = 0.0;
  double screens = 0.0;
  double cpu_seconds = 0.0;  // thread CPU time of planning

  void add(const RunRecord& r);
  void add(const RunTotals& other);
  // `total` (one of the sums above) over the runs; 0 for a cell with no run.
  double mean(double total) const { return runs > 0 ? total / runs : 0.0; }
  // `total` over the steps planned; 0 for a cell with no step.
  double per_step(double total) const { return steps > 0 ? total / steps : 0.0; }
};

// The stored runs of one (condition, variant), in task order, and their totals.
struct CellRuns {
  std::vector<const RunRecord*> runs;  // into the RunSet they were made from
  RunTotals totals;
};

// cells[condition][variant] for every condition and variant of `runs`, empty cells
// included.
std::vector<std::vector<CellRuns>> cells_of(const RunSet& runs);

// load_runs(db), or, when no run is stored yet, the layout and the failures alone (a
// table of empty cells rather than an error).
RunSet load_runs_or_layout(sql::Database& db);

}  // namespace swarmbench
