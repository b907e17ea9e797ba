#include "analysis/export.hpp"

#include <vector>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string json_string(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': q += "\\\""; break;
      case '\\': q += "\\\\"; break;
      case '\n': q += "\\n"; break;
      case '\t': q += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          q += fmt::format("\\u{:04x}", static_cast<int>(c));
        } else {
          q += c;
        }
    }
  }
  return q + "\"";
}

// The query for a table: runs with one column per parameter name in the database.
std::string query_for(sql::Database& db, const std::string& table) {
  const std::string keys =
      "tasks.task_id AS task_id, tasks.condition AS condition, tasks.variant AS variant, tasks.run AS run, "
      "conditions.label AS condition_label, conditions.problem AS problem, conditions.robots AS n_robots, "
      "conditions.obstacles AS n_obstacles, conditions.speed AS speed, conditions.horizon AS horizon, "
      "conditions.width AS width, conditions.mode AS mode, conditions.budget_per_robot AS budget_per_robot, "
      "conditions.screen_cost AS screen_cost, "
      "variants.algorithm AS algorithm, variants.label AS variant_label";
  const std::string joins =
      "JOIN tasks USING (task_id) JOIN conditions ON conditions.condition = tasks.condition "
      "JOIN variants ON variants.variant = tasks.variant";
  if (table == "steps") {
    return "SELECT " + keys + ", steps.t AS t, steps.utd AS utd, steps.evaluations AS evaluations, "
           "steps.screen_calls AS screen_calls, steps.planning_cpu_seconds AS planning_cpu_seconds, "
           "steps.planning_seconds AS planning_seconds FROM steps " + joins + " ORDER BY task_id, t";
  }
  if (table == "robots") {
    return "SELECT " + keys + ", robots.robot AS robot, robots.path_length AS path_length, "
           "robots.ideal_path_length AS ideal_path_length, robots.capture_step AS capture_step, "
           "robots.collisions_box_blocked AS collisions_box_blocked, robots.collisions_box_swept AS "
           "collisions_box_swept, robots.collisions_robot AS collisions_robot, robots.collisions_wall AS "
           "collisions_wall FROM robots " + joins + " ORDER BY task_id, robot";
  }
  if (table != "runs") throw Error(fmt::format("--table: '{}' is not allowed; allowed runs, steps, robots", table));
  std::string params;
  sql::Statement names(db, "SELECT DISTINCT name FROM variant_params ORDER BY name");
  while (names.step()) {
    const std::string n = names.text(0);
    params += fmt::format(", (SELECT value FROM variant_params vp WHERE vp.variant = tasks.variant AND vp.name = '{}') "
                          "AS param_{}", n, n);
  }
  return "SELECT " + keys + params +
         ", tasks.world_seed AS world_seed, tasks.optimizer_seed AS optimizer_seed, runs.tpd, runs.autd, runs.success, "
         "runs.captured, runs.robots, runs.steps, runs.collisions_obstacle, runs.collisions_robot, "
         "runs.collisions_box_blocked, runs.collisions_box_swept, runs.collisions_wall, "
         "runs.min_clearance_obstacle, runs.min_clearance_robot, runs.path_length, runs.ideal_path_length, "
         "runs.evaluations, runs.screen_calls, runs.planning_cpu_seconds, runs.planning_seconds, runs.wall_seconds, runs.finished_utc, runs.host, "
         "runs.swarmbench_version, runs.git_describe, runs.compiler, runs.build_type FROM runs " + joins +
         " ORDER BY task_id";
}

std::string cell(const sql::Statement& q, int c, bool numeric_as_json) {
  if (q.is_null(c)) return numeric_as_json ? "null" : "";
  return q.text(c);  // SQLite renders REAL with 15 significant digits, INTEGER exactly
}

}  // namespace

void export_table(sql::Database& db, const std::string& table, ExportFormat format, std::ostream& out) {
  sql::Statement q(db, query_for(db, table));
  const int n = q.columns();
  std::vector<std::string> names;
  for (int c = 0; c < n; ++c) names.push_back(q.column_name(c));
  if (format == ExportFormat::csv) {
    for (int c = 0; c < n; ++c) out << (c ? "," : "") << csv_field(names[static_cast<std::size_t>(c)]);
    out << '\n';
  } else {
    out << "[";
  }
  bool first = true;
  while (q.step()) {
    if (format == ExportFormat::csv) {
      for (int c = 0; c < n; ++c) out << (c ? "," : "") << csv_field(cell(q, c, false));
      out << '\n';
    } else {
      out << (first ? "\n  {" : ",\n  {");
      for (int c = 0; c < n; ++c) {
        const std::string& name = names[static_cast<std::size_t>(c)];
        out << (c ? ", " : "") << json_string(name) << ": ";
        const bool text_column = name.find("label") != std::string::npos || name == "mode" || name == "algorithm" ||
                                 name.find("seed") != std::string::npos || name == "finished_utc" || name == "host" ||
                                 name == "swarmbench_version" || name == "git_describe" || name == "compiler" ||
                                 name == "build_type";
        out << (q.is_null(c) ? "null" : text_column ? json_string(q.text(c)) : q.text(c));
      }
      out << "}";
    }
    first = false;
  }
  if (format == ExportFormat::json) out << (first ? "]\n" : "\n]\n");
}

}  // namespace swarmbench
