#include "analysis/run_records.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

// UTD half-time of one run's curve (t = 0, 1, ...), censored at `horizon`.
double half_time(const std::vector<double>& utd, int horizon) {
  if (utd.empty() || utd.front() <= 0.0) return 0.0;
  const double half = 0.5 * utd.front();
  for (std::size_t t = 1; t < utd.size(); ++t) {
    if (utd[t] <= half) return static_cast<double>(t - 1) + (utd[t - 1] - half) / (utd[t - 1] - utd[t]);
  }
  return horizon;
}

struct RobotRow {
  double path_length = 0.0;
  int capture_step = -1;  // -1: never captured
};
struct RobotMeans {
  double capture_time = 0.0;
  double move_per_v = 0.0;
};

// A run's per-robot means (RunRecord::robot_capture_time, move_per_v); a robot that
// never moved (captured at step 0) counts in the capture time only.
RobotMeans robot_means(const std::vector<RobotRow>& robots, int steps, int horizon, double speed) {
  RobotMeans out;
  double moved = 0;
  for (const RobotRow& b : robots) {
    const bool captured = b.capture_step >= 0;
    out.capture_time += captured ? b.capture_step : horizon;
    const int steps_moved = captured ? b.capture_step : steps;
    if (steps_moved > 0 && speed > 0) {
      out.move_per_v += b.path_length / (steps_moved * speed);
      ++moved;
    }
  }
  if (!robots.empty()) out.capture_time /= static_cast<double>(robots.size());
  if (moved > 0) out.move_per_v /= moved;
  return out;
}

using Q = const sql::Statement&;  // the query of load_runs, at a stored run

// The RunRecord fields read from a stored run, each with the column it is read from:
// the query's select list is made from these lines, so each field reads the column its
// line names, wherever that stands in the select list.
struct RecordColumn {
  const char* column;  // as the query names it: "runs.tpd"
  void (*read)(RunRecord& r, Q q, int at);
};
constexpr RecordColumn record_columns[] = {
    {"task_id", [](RunRecord& r, Q q, int at) { r.task = q.integer(at); }},
    {"tasks.condition", [](RunRecord& r, Q q, int at) { r.condition = static_cast<std::size_t>(q.integer(at)); }},
    {"tasks.variant", [](RunRecord& r, Q q, int at) { r.variant = static_cast<std::size_t>(q.integer(at)); }},
    {"tasks.run", [](RunRecord& r, Q q, int at) { r.run = static_cast<int>(q.integer(at)); }},
    // stored as 16 hex digits
    {"tasks.world_seed", [](RunRecord& r, Q q, int at) { r.world_seed = std::stoull(q.text(at), nullptr, 16); }},
    {"runs.tpd", [](RunRecord& r, Q q, int at) { r.tpd = q.real(at); }},
    {"runs.autd", [](RunRecord& r, Q q, int at) { r.autd = q.real(at); }},
    {"runs.success", [](RunRecord& r, Q q, int at) { r.success = q.integer(at) != 0; }},
    {"runs.robots", [](RunRecord& r, Q q, int at) { r.robots = static_cast<int>(q.integer(at)); }},
    {"runs.steps", [](RunRecord& r, Q q, int at) { r.steps = static_cast<int>(q.integer(at)); }},
    {"runs.collisions_box_blocked", [](RunRecord& r, Q q, int at) { r.box_blocked = static_cast<int>(q.integer(at)); }},
    {"runs.collisions_box_swept", [](RunRecord& r, Q q, int at) { r.box_swept = static_cast<int>(q.integer(at)); }},
    {"runs.collisions_robot",
     [](RunRecord& r, Q q, int at) { r.robot_collisions = static_cast<int>(q.integer(at)); }},
    {"runs.collisions_wall", [](RunRecord& r, Q q, int at) { r.wall = static_cast<int>(q.integer(at)); }},
    {"runs.evaluations", [](RunRecord& r, Q q, int at) { r.evaluations = static_cast<double>(q.integer(at)); }},
    {"runs.screen_calls", [](RunRecord& r, Q q, int at) { r.screens = static_cast<double>(q.integer(at)); }},
    {"runs.planning_cpu_seconds", [](RunRecord& r, Q q, int at) { r.cpu_seconds = q.real(at); }},
};

std::string record_select_list() {
  std::string out;
  for (const RecordColumn& c : record_columns) out += (out.empty() ? "" : ", ") + std::string(c.column);
  return out;
}

}  // namespace

std::string label_without(const std::string& label, std::initializer_list<std::string_view> keys,
                          const std::string& empty) {
  std::string out;
  std::size_t start = 0;
  while (start <= label.size()) {
    const std::size_t end = std::min(label.find(' ', start), label.size());
    const std::string_view word(label.data() + start, end - start);
    const bool dropped = std::any_of(keys.begin(), keys.end(), [&](std::string_view k) { return word.starts_with(k); });
    if (!word.empty() && !dropped) {
      if (!out.empty()) out += ' ';
      out.append(word);
    }
    start = end + 1;
  }
  return out.empty() ? empty : out;
}

double axis_value(const ConditionInfo& c, WorldAxis a) {
  return a == WorldAxis::robots ? c.robots : a == WorldAxis::obstacles ? c.obstacles : c.speed;
}
const char* axis_symbol(WorldAxis a) { return a == WorldAxis::robots ? "n" : a == WorldAxis::obstacles ? "m" : "v"; }
const char* axis_name(WorldAxis a) {
  return a == WorldAxis::robots ? "robots" : a == WorldAxis::obstacles ? "obstacles" : "speed";
}

std::vector<double> RunSet::levels(WorldAxis axis) const {
  std::vector<double> out;
  for (const RunRecord& r : runs) out.push_back(axis_value(conditions[r.condition], axis));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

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

std::map<long long, StepCurve> load_step_curves(sql::Database& db) {
  std::map<long long, StepCurve> out;
  sql::Statement q(db, "SELECT task_id, utd, planning_cpu_seconds FROM steps ORDER BY task_id, t");
  while (q.step()) {
    StepCurve& c = out[q.integer(0)];
    c.utd.push_back(q.real(1));
    c.planning_cpu.push_back(c.spent);
    c.spent += q.kind(2) == sql::Statement::Kind::null ? 0.0 : q.real(2);  // the plan made at t, for t + 1
  }
  return out;
}

std::vector<FailedTask> load_failures(sql::Database& db) {
  std::vector<FailedTask> out;
  if (!sql::has_table(db, "failures")) return out;
  sql::Statement f(db, "SELECT task_id, condition, variant, run, message, failed_utc FROM failures "
                       "JOIN tasks USING (task_id) ORDER BY task_id");
  while (f.step()) {
    out.push_back({f.integer(0), static_cast<std::size_t>(f.integer(1)), static_cast<std::size_t>(f.integer(2)),
                   static_cast<int>(f.integer(3)), f.text(4), f.text(5)});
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
    sql::Statement q(db, "SELECT label, problem, robots, obstacles, speed, horizon, screen_cost FROM conditions "
                         "ORDER BY condition");
    while (q.step()) {
      s.conditions.push_back({q.text(0), static_cast<int>(q.integer(1)), static_cast<int>(q.integer(2)),
                              static_cast<int>(q.integer(3)), q.real(4),
                              label_without(q.text(0), {"problem=", "robots=", "obstacles=", "speed=", "width=", "density="},
                                            "all conditions"),
                              static_cast<int>(q.integer(5)), q.real(6)});
    }
  }
  {
    sql::Statement q(db, "SELECT label FROM variants ORDER BY variant");
    while (q.step()) s.variants.push_back(q.text(0));
  }
  {
    sql::Statement q(db, "SELECT count(*) FROM tasks");
    if (q.step()) s.tasks = static_cast<std::size_t>(q.integer(0));
  }
  return s;
}

RunSet load_runs(sql::Database& db) { return load_runs(db, load_step_curves(db)); }

RunSet load_runs(sql::Database& db, const std::map<long long, StepCurve>& curves) {
  RunSet s = load_layout(db);
  std::map<long long, double> below;  // task -> sum of P_ideal - L over robots short of the ideal
  {
    sql::Statement q(db, "SELECT task_id, total(ideal_path_length - path_length) FROM robots "
                         "WHERE path_length < ideal_path_length GROUP BY task_id");
    while (q.step()) below[q.integer(0)] = q.real(1);
  }
  std::map<long long, std::vector<RobotRow>> robots;
  {
    sql::Statement q(db, "SELECT task_id, path_length, capture_step FROM robots ORDER BY task_id, robot");
    while (q.step()) {
      const bool captured = q.kind(2) != sql::Statement::Kind::null;
      robots[q.integer(0)].push_back({q.real(1), captured ? static_cast<int>(q.integer(2)) : -1});
    }
  }
  sql::Statement q(db, "SELECT " + record_select_list() + " FROM runs JOIN tasks USING (task_id) ORDER BY task_id");
  while (q.step()) {
    RunRecord r;
    for (std::size_t c = 0; c < std::size(record_columns); ++c) record_columns[c].read(r, q, static_cast<int>(c));
    if (r.condition >= s.conditions.size() || r.variant >= s.variants.size()) {
      throw Error(s.experiment + ": a run names a condition or variant the database does not have");
    }
    const int horizon = s.conditions[r.condition].horizon;
    const auto curve = curves.find(r.task);
    r.t50 = curve == curves.end() ? horizon : half_time(curve->second.utd, horizon);
    r.capture_time = r.success ? r.steps : horizon;
    const auto of_run = robots.find(r.task);
    if (of_run != robots.end()) {
      const RobotMeans m = robot_means(of_run->second, r.steps, horizon, s.conditions[r.condition].speed);
      r.robot_capture_time = m.capture_time;
      r.move_per_v = m.move_per_v;
    }
    const auto short_of_ideal = below.find(r.task);
    r.tpd_below_ideal = short_of_ideal == below.end() ? 0.0 : short_of_ideal->second;
    s.runs.push_back(r);
  }
  s.failures = load_failures(db);
  if (s.runs.empty()) {
    // The file, not only the experiment: several databases may hold one experiment.
    const std::string name =
        s.experiment.empty() ? db.path() : fmt::format("{} (experiment '{}')", db.path(), s.experiment);
    if (s.failures.empty()) throw Error(name + " has no stored runs");
    throw Error(fmt::format("{} has no stored runs; {} of its {} tasks failed, the first (task {}) with: {}", name,
                            s.failures.size(), s.tasks, s.failures.front().task, s.failures.front().message));
  }
  return s;
}

}  // namespace swarmbench
