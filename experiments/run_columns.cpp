#include "experiments/run_columns.hpp"

#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "core/error.hpp"
#include "swarmbench/version.hpp"

namespace swarmbench {
namespace {

using Run = const StoredRun&;
using Row = std::size_t;
using Value = StoredValue;

const EpisodeMetrics& metrics_of(Run run) { return run.result.metrics; }
Value integer_value(std::int64_t v) { return v; }
Value count_value(std::size_t n) { return static_cast<std::int64_t>(n); }
Value task_id_value(Run run, Row) { return count_value(run.result.task.id); }

// Σ L_i (or Σ P_ideal_i with `ideal`) over the run's robots, in robot order.
double path_total(const EpisodeMetrics& m, bool ideal) {
  double total = 0.0;
  for (int i = 0; i < m.robots; ++i) total += ideal ? m.ideal_path_length[i] : m.path_length[i];
  return total;
}

// The step at which the team's first robot reached its goal, or NULL when none did.
Value first_capture_step(Run run, Row) {
  int first = -1;
  for (const int step : metrics_of(run).capture_step) {
    if (step >= 0 && (first < 0 || step < first)) first = step;
  }
  return first < 0 ? Value{} : integer_value(first);
}

// The columns of `runs`: one row per finished task.
std::span<const RunColumn> runs_columns() {
  using enum ColumnRole;
  static const RunColumn columns[] = {
      {"task_id", "INTEGER PRIMARY KEY REFERENCES tasks", key, task_id_value},
      {"tpd", "REAL NOT NULL", reproducible, [](Run r, Row) -> Value { return metrics_of(r).tpd; }},
      {"autd", "REAL NOT NULL", reproducible, [](Run r, Row) -> Value { return metrics_of(r).autd; }},
      {"success", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).success ? 1 : 0); }},
      {"captured", "INTEGER NOT NULL", reproducible, [](Run r, Row) { return integer_value(metrics_of(r).captured); }},
      {"robots", "INTEGER NOT NULL", reproducible, [](Run r, Row) { return integer_value(metrics_of(r).robots); }},
      {"steps", "INTEGER NOT NULL", reproducible, [](Run r, Row) { return integer_value(metrics_of(r).steps); }},
      {"collisions_obstacle", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).collisions.boxes()); }},
      {"collisions_robot", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).collisions.robot); }},
      {"collisions_box_blocked", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).collisions.box_blocked); }},
      {"collisions_box_swept", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).collisions.box_swept); }},
      {"collisions_wall", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return integer_value(metrics_of(r).collisions.wall); }},
      {"min_clearance_obstacle", "REAL NOT NULL", reproducible,
       [](Run r, Row) -> Value { return metrics_of(r).min_clearance_obstacle; }},
      {"min_clearance_robot", "REAL NOT NULL", reproducible,
       [](Run r, Row) -> Value { return metrics_of(r).min_clearance_robot; }},
      {"path_length", "REAL NOT NULL", reproducible,
       [](Run r, Row) -> Value { return path_total(metrics_of(r), false); }},
      {"ideal_path_length", "REAL NOT NULL", reproducible,
       [](Run r, Row) -> Value { return path_total(metrics_of(r), true); }},
      {"evaluations", "INTEGER NOT NULL", reproducible,
       [](Run r, Row) { return count_value(metrics_of(r).evaluations); }},
      {"screen_calls", "INTEGER NOT NULL", reproducible, [](Run r, Row) { return count_value(metrics_of(r).screens); }},
      {"planning_cpu_seconds", "REAL NOT NULL", measured,
       [](Run r, Row) -> Value { return metrics_of(r).planning_cpu_seconds; }},
      {"planning_seconds", "REAL NOT NULL", measured,
       [](Run r, Row) -> Value { return metrics_of(r).planning_seconds; }},
      {"wall_seconds", "REAL NOT NULL", measured, [](Run r, Row) -> Value { return r.result.wall_seconds; }},
      {"finished_utc", "TEXT NOT NULL", provenance, [](Run r, Row) -> Value { return r.finished_utc; }},
      {"host", "TEXT NOT NULL", provenance, [](Run r, Row) -> Value { return r.host; }},
      {"swarmbench_version", "TEXT NOT NULL", provenance,
       [](Run, Row) -> Value { return std::string(build_info::version); }},
      {"git_describe", "TEXT NOT NULL", provenance,
       [](Run, Row) -> Value { return std::string(build_info::git_describe); }},
      {"compiler", "TEXT NOT NULL", provenance, [](Run, Row) -> Value { return std::string(build_info::compiler); }},
      {"build_type", "TEXT NOT NULL", provenance,
       [](Run, Row) -> Value { return std::string(build_info::build_type); }},
      // Columns added since schema 5 go last, so a migrated database has a new one's layout.
      {"first_capture_step", "INTEGER", reproducible, first_capture_step},  // NULL: no robot captured by H
  };
  return columns;
}

// The columns of `robots`: one row per run and robot i.
std::span<const RunColumn> robots_columns() {
  using enum ColumnRole;
  static const RunColumn columns[] = {
      {"task_id", "INTEGER NOT NULL REFERENCES runs", key, task_id_value},
      {"robot", "INTEGER NOT NULL", key, [](Run, Row i) { return count_value(i); }},
      {"path_length", "REAL NOT NULL", reproducible,
       [](Run r, Row i) -> Value { return metrics_of(r).path_length[i]; }},
      {"ideal_path_length", "REAL NOT NULL", reproducible,
       [](Run r, Row i) -> Value { return metrics_of(r).ideal_path_length[i]; }},
      {"capture_step", "INTEGER", reproducible,  // NULL: not captured by H
       [](Run r, Row i) {
         const int step = metrics_of(r).capture_step[i];
         return step < 0 ? Value{} : integer_value(step);
       }},
      {"collisions_box_blocked", "INTEGER NOT NULL", reproducible,
       [](Run r, Row i) { return integer_value(metrics_of(r).robot_collisions[i].box_blocked); }},
      {"collisions_box_swept", "INTEGER NOT NULL", reproducible,
       [](Run r, Row i) { return integer_value(metrics_of(r).robot_collisions[i].box_swept); }},
      {"collisions_robot", "INTEGER NOT NULL", reproducible,
       [](Run r, Row i) { return integer_value(metrics_of(r).robot_collisions[i].robot); }},
      {"collisions_wall", "INTEGER NOT NULL", reproducible,
       [](Run r, Row i) { return integer_value(metrics_of(r).robot_collisions[i].wall); }},
  };
  return columns;
}

// The costs of the step t -> t+1, NULL from the step the episode ended at on.
template <typename T>
Value step_cost(const std::vector<T>& costs, std::size_t t) {
  if (t >= costs.size()) return {};
  if constexpr (std::is_floating_point_v<T>) {
    return costs[t];
  } else {
    return count_value(costs[t]);
  }
}

// The columns of `steps`: one row per run and t = 0..H.
std::span<const RunColumn> steps_columns() {
  using enum ColumnRole;
  static const RunColumn columns[] = {
      {"task_id", "INTEGER NOT NULL REFERENCES runs", key, task_id_value},
      {"t", "INTEGER NOT NULL", key, [](Run, Row t) { return count_value(t); }},
      {"utd", "REAL NOT NULL", reproducible, [](Run r, Row t) -> Value { return metrics_of(r).utd[t]; }},
      {"evaluations", "INTEGER", reproducible,
       [](Run r, Row t) { return step_cost(r.result.step_costs.evaluations, t); }},
      {"screen_calls", "INTEGER", reproducible, [](Run r, Row t) { return step_cost(r.result.step_costs.screens, t); }},
      {"planning_cpu_seconds", "REAL", measured,
       [](Run r, Row t) { return step_cost(r.result.step_costs.cpu_seconds, t); }},
      {"planning_seconds", "REAL", measured, [](Run r, Row t) { return step_cost(r.result.step_costs.seconds, t); }},
  };
  return columns;
}

void bind_value(sql::Statement& q, int at, const StoredValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    q.bind(at, *i);
  } else if (const auto* d = std::get_if<double>(&v)) {
    q.bind(at, *d);
  } else if (const auto* s = std::get_if<std::string>(&v)) {
    q.bind(at, *s);
  } else {
    q.bind_null(at);
  }
}

}  // namespace

const std::array<RunTable, 3>& run_tables() {
  static const std::array<RunTable, 3> tables{{
      {"runs", nullptr, "", [](const TaskResult&) -> std::size_t { return 1; }, runs_columns()},
      {"robots", "robot", "PRIMARY KEY (task_id, robot)",
       [](const TaskResult& r) { return static_cast<std::size_t>(r.metrics.robots); }, robots_columns()},
      {"steps", "t", "PRIMARY KEY (task_id, t)", [](const TaskResult& r) { return r.metrics.utd.size(); },
       steps_columns()},
  }};
  return tables;
}

const RunTable& run_table(std::string_view name) {
  for (const RunTable& t : run_tables()) {
    if (name == t.name) return t;
  }
  throw Error(fmt::format("no run table '{}'; the run tables are runs, robots and steps", name));
}

std::string RunTable::create_sql() const {
  std::string text = fmt::format("CREATE TABLE {} (", name);
  for (const RunColumn& c : columns) {
    text += fmt::format("{}\n  {} {}", &c == columns.data() ? "" : ",", c.name, c.declaration);
  }
  if (*constraints != '\0') text += fmt::format(",\n  {}", constraints);
  return text + ");\n";
}

std::string RunTable::insert_sql() const {
  std::string names;
  std::string marks;
  for (const RunColumn& c : columns) {
    names += fmt::format("{}{}", names.empty() ? "" : ", ", c.name);
    marks += marks.empty() ? "?" : ", ?";
  }
  return fmt::format("INSERT INTO {} ({}) VALUES ({})", name, names, marks);
}

std::vector<const RunColumn*> RunTable::reproducible_columns() const {
  std::vector<const RunColumn*> out;
  for (const RunColumn& c : columns) {
    if (c.role == ColumnRole::reproducible) out.push_back(&c);
  }
  return out;
}

const RunColumn* RunTable::find(std::string_view column) const {
  for (const RunColumn& c : columns) {
    if (column == c.name) return &c;
  }
  return nullptr;
}

void insert_run_rows(sql::Database& db, const StoredRun& run) {
  for (const RunTable& table : run_tables()) {
    sql::Statement insert(db, table.insert_sql());
    const std::size_t rows = table.rows(run.result);
    for (std::size_t row = 0; row < rows; ++row) {
      for (std::size_t c = 0; c < table.columns.size(); ++c) {
        bind_value(insert, static_cast<int>(c) + 1, table.columns[c].value(run, row));
      }
      insert.run();
    }
  }
}

std::span<const ColumnMigration> column_migrations() {
  static const ColumnMigration migrations[] = {
      {6, "runs", "first_capture_step", "(SELECT min(capture_step) FROM robots WHERE robots.task_id = runs.task_id)"},
  };
  return migrations;
}

double comparable_value(const StoredValue& value) {
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&value)) return *d;
  return std::numeric_limits<double>::quiet_NaN();
}

bool same_bits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::vector<std::pair<std::string, double>> reproducible_run_values(const TaskResult& result) {
  const StoredRun run{result, {}, {}};
  std::vector<std::pair<std::string, double>> out;
  for (const RunColumn* c : run_table("runs").reproducible_columns()) {
    out.emplace_back(c->name, comparable_value(c->value(run, 0)));
  }
  return out;
}

}  // namespace swarmbench
