#include "analysis/run_records.hpp"

#include <algorithm>

#include "analysis/results_table.hpp"
#include "core/error.hpp"

namespace swarmbench {

std::size_t RunSet::variant(const std::string& label) const {
  return static_cast<std::size_t>(std::find(variants.begin(), variants.end(), label) - variants.begin());
}

std::vector<std::string> RunSet::groups() const {
  std::vector<std::string> out;
  for (const ConditionInfo& c : conditions) {
    if (std::find(out.begin(), out.end(), c.group) == out.end()) out.push_back(c.group);
  }
  return out;
}

RunSet RunSet::only_group(const std::string& group) const {
  RunSet out = *this;
  out.runs.clear();
  for (const RunRecord& r : runs) {
    if (conditions[r.condition].group == group) out.runs.push_back(r);
  }
  return out;
}

RunSet load_layout(sql::Database& db) {
  RunSet s;
  {
    sql::Statement q(db, "SELECT name, runs FROM experiment WHERE id = 1");
    if (q.step()) {
      s.experiment = q.text(0);
      s.runs_per_cell = static_cast<int>(q.integer(1));
    }
  }
  {
    sql::Statement q(db, "SELECT label, problem, robots, obstacles, speed FROM conditions ORDER BY condition");
    while (q.step()) {
      s.conditions.push_back({q.text(0), static_cast<int>(q.integer(1)), static_cast<int>(q.integer(2)),
                              static_cast<int>(q.integer(3)), q.real(4), label_without_problem(q.text(0))});
    }
  }
  {
    sql::Statement q(db, "SELECT label FROM variants ORDER BY variant");
    while (q.step()) s.variants.push_back(q.text(0));
  }
  return s;
}

RunSet load_runs(sql::Database& db) {
  RunSet s = load_layout(db);
  sql::Statement q(db,
                   "SELECT tasks.condition, tasks.variant, tasks.run, tpd, autd, success, robots, steps, "
                   "collisions_box_blocked, collisions_box_swept, collisions_robot, collisions_wall, evaluations, "
                   "screen_calls, planning_cpu_seconds, task_id FROM runs JOIN tasks USING (task_id) ORDER BY task_id");
  while (q.step()) {
    RunRecord r;
    r.condition = static_cast<std::size_t>(q.integer(0));
    r.variant = static_cast<std::size_t>(q.integer(1));
    r.run = static_cast<int>(q.integer(2));
    r.tpd = q.real(3);
    r.autd = q.real(4);
    r.success = q.integer(5) != 0;
    r.robots = static_cast<int>(q.integer(6));
    r.steps = static_cast<int>(q.integer(7));
    r.box_blocked = static_cast<int>(q.integer(8));
    r.box_swept = static_cast<int>(q.integer(9));
    r.robot_collisions = static_cast<int>(q.integer(10));
    r.wall = static_cast<int>(q.integer(11));
    r.evaluations = static_cast<double>(q.integer(12));
    r.screens = static_cast<double>(q.integer(13));
    r.cpu_seconds = q.real(14);
    r.task = q.integer(15);
    if (r.condition >= s.conditions.size() || r.variant >= s.variants.size()) {
      throw Error(s.experiment + ": a run names a condition or variant the database does not have");
    }
    s.runs.push_back(r);
  }
  if (s.runs.empty()) throw Error((s.experiment.empty() ? std::string("the experiment") : s.experiment) + ": has no stored runs");
  return s;
}

}  // namespace swarmbench
