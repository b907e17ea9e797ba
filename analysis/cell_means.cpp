#include "analysis/cell_means.hpp"

namespace swarmbench {

void RunTotals::add(const RunRecord& r) {
  runs += 1;
  tpd += r.tpd;
  tpd_per_robot += r.robots > 0 ? r.tpd / r.robots : 0.0;
  autd += r.autd;
  success += r.success ? 1 : 0;
  box_blocked += r.box_blocked;
  box_swept += r.box_swept;
  robot_collisions += r.robot_collisions;
  wall += r.wall;
  collisions += r.box_blocked + r.box_swept + r.robot_collisions + r.wall;
  capture_time += r.capture_time;
  robot_capture_time += r.robot_capture_time;
  move_per_v += r.move_per_v;
  tpd_below_ideal += r.tpd_below_ideal;
  steps += r.steps;
  evaluations += r.evaluations;
  screens += r.screens;
  cpu_seconds += r.cpu_seconds;
}

void RunTotals::add(const RunTotals& o) {
  runs += o.runs;
  tpd += o.tpd;
  tpd_per_robot += o.tpd_per_robot;
  autd += o.autd;
  success += o.success;
  box_blocked += o.box_blocked;
  box_swept += o.box_swept;
  robot_collisions += o.robot_collisions;
  wall += o.wall;
  collisions += o.collisions;
  capture_time += o.capture_time;
  robot_capture_time += o.robot_capture_time;
  move_per_v += o.move_per_v;
  tpd_below_ideal += o.tpd_below_ideal;
  steps += o.steps;
  evaluations += o.evaluations;
  screens += o.screens;
  cpu_seconds += o.cpu_seconds;
}

std::vector<std::vector<CellRuns>> cells_of(const RunSet& s) {
  std::vector<std::vector<CellRuns>> cells(s.conditions.size(), std::vector<CellRuns>(s.variants.size()));
  for (const RunRecord& r : s.runs) {
    CellRuns& c = cells.at(r.condition).at(r.variant);
    c.runs.push_back(&r);
    c.totals.add(r);
  }
  return cells;
}

RunSet load_runs_or_layout(sql::Database& db) {
  sql::Statement q(db, "SELECT count(*) FROM runs");
  if (q.step() && q.integer(0) > 0) return load_runs(db);
  RunSet s = load_layout(db);
  s.failures = load_failures(db);
  return s;
}

}  // namespace swarmbench
