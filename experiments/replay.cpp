#include "experiments/replay.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/run_columns.hpp"
#include "experiments/runner.hpp"
#include "experiments/spec.hpp"
#include "experiments/trajectory_rows.hpp"

namespace swarmbench {
namespace {

constexpr double null_value = std::numeric_limits<double>::quiet_NaN();

double column_value(const sql::Statement& q, int c) { return q.is_null(c) ? null_value : q.real(c); }

// "a, b, c": the columns' names, for a select list.
std::string column_list(const std::vector<const RunColumn*>& columns) {
  std::string out;
  for (const RunColumn* c : columns) out += (out.empty() ? "" : ", ") + std::string(c->name);
  return out;
}

// Every stored row of `table` (robots or steps) of task `id` against the replayed run's
// row of the same key, one value per reproducible column ("robots[3].path_length"), a
// row the run does not have compared with NULLs; then the counts ("robots.count").
template <typename Add>
void compare_rows(sql::Database& db, const RunTable& table, std::int64_t id, const TaskResult& replayed, Add add) {
  const std::vector<const RunColumn*> columns = table.reproducible_columns();
  sql::Statement q(db, fmt::format("SELECT {}, {} FROM {} WHERE task_id = ? ORDER BY {}", table.row_key,
                                   column_list(columns), table.name, table.row_key));
  q.bind(1, id);
  const StoredRun run{replayed, {}, {}};
  const std::size_t rows = table.rows(replayed);
  std::size_t stored = 0;
  while (q.step()) {
    ++stored;
    const auto row = static_cast<std::size_t>(q.integer(0));
    const std::string at = fmt::format("{}[{}].", table.name, row);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      add(at + columns[c]->name, column_value(q, 1 + static_cast<int>(c)),
          row < rows ? comparable_value(columns[c]->value(run, row)) : null_value);
    }
  }
  add(fmt::format("{}.count", table.name), static_cast<double>(stored), static_cast<double>(rows));
}

// Walks two lists sorted by `key`, calling on(stored, replayed) once per key, with
// nullptr for the list that lacks it: a missing or extra row is compared with NULLs.
template <typename Row, typename Key, typename On>
void merge_by_key(const std::vector<Row>& stored, const std::vector<Row>& replayed, Key key, On on) {
  std::size_t s = 0;
  std::size_t r = 0;
  while (s < stored.size() || r < replayed.size()) {
    if (r == replayed.size() || (s < stored.size() && key(stored[s]) < key(replayed[r]))) {
      on(&stored[s++], nullptr);
    } else if (s == stored.size() || key(replayed[r]) < key(stored[s])) {
      on(nullptr, &replayed[r++]);
    } else {
      on(&stored[s++], &replayed[r++]);
    }
  }
}

// The task's stored trajectories and collisions, one ordered query each.
std::vector<TrajectoryRow> stored_trajectory(sql::Database& db, std::int64_t id) {
  std::string columns;
  for (const char* c : trajectory_columns) columns += std::string(", ") + c;
  sql::Statement q(db, "SELECT t, kind, id" + columns + " FROM trajectories WHERE task_id = ? ORDER BY t, kind, id");
  q.bind(1, id);
  std::vector<TrajectoryRow> rows;
  while (q.step()) {
    TrajectoryRow& row = rows.emplace_back();
    row.t = static_cast<int>(q.integer(0));
    row.kind = q.text(1);
    row.id = static_cast<int>(q.integer(2));
    for (std::size_t c = 0; c < row.values.size(); ++c) row.values[c] = column_value(q, 3 + static_cast<int>(c));
  }
  return rows;
}

std::vector<CollisionRow> stored_collisions(sql::Database& db, std::int64_t id) {
  sql::Statement q(db, "SELECT step, robot, kind, other, blocked FROM collisions WHERE task_id = ? ORDER BY step, "
                       "robot, kind, other");
  q.bind(1, id);
  std::vector<CollisionRow> rows;
  while (q.step()) {
    rows.push_back({static_cast<int>(q.integer(0)), static_cast<int>(q.integer(1)), q.text(2),
                    static_cast<int>(q.integer(3)), q.integer(4) != 0});
  }
  return rows;
}

// Every stored trajectory value and collision against the replayed recording's rows.
template <typename Add>
void compare_trajectory(const std::vector<TrajectoryRow>& stored_rows, const std::vector<CollisionRow>& stored_events,
                        const Recording& rec, Add add) {
  const std::vector<TrajectoryRow> rows = trajectory_rows(rec);
  merge_by_key(
      stored_rows, rows, [](const TrajectoryRow& r) { return std::tie(r.t, r.kind, r.id); },
      [&](const TrajectoryRow* s, const TrajectoryRow* r) {
        const TrajectoryRow& at = s != nullptr ? *s : *r;
        const std::string name = fmt::format("trajectories[t={}].{}[{}].", at.t, at.kind, at.id);
        for (std::size_t c = 0; c < trajectory_columns.size(); ++c) {
          add(name + trajectory_columns[c], s != nullptr ? s->values[c] : null_value,
              r != nullptr ? r->values[c] : null_value);
        }
      });
  add("trajectories.count", static_cast<double>(stored_rows.size()), static_cast<double>(rows.size()));
  const std::vector<CollisionRow> events = collision_rows(rec);
  const auto blocked = [](const CollisionRow* c) { return c == nullptr ? null_value : c->blocked ? 1.0 : 0.0; };
  merge_by_key(
      stored_events, events, [](const CollisionRow& c) { return std::tie(c.step, c.robot, c.kind, c.other); },
      [&](const CollisionRow* s, const CollisionRow* r) {
        const CollisionRow& at = s != nullptr ? *s : *r;
        add(fmt::format("collisions[step={}].robot[{}].{}[{}].blocked", at.step, at.robot, at.kind, at.other),
            blocked(s), blocked(r));
      });
  add("collisions.count", static_cast<double>(stored_events.size()), static_cast<double>(events.size()));
}

// The task's stored anytime traces against the replayed ones, point by point.
template <typename Add>
void compare_convergence(sql::Database& db, std::int64_t id, const std::vector<ConvergenceTrace>& traces, Add add) {
  std::vector<ConvergenceRow> stored;
  sql::Statement q(db, "SELECT step, part, solver, dimension, evaluations, screens, best_f FROM convergence WHERE "
                       "task_id = ? ORDER BY step, part, solver, evaluations, screens");
  for (q.bind(1, id); q.step();) {
    stored.push_back({static_cast<int>(q.integer(0)), static_cast<int>(q.integer(1)), static_cast<int>(q.integer(2)),
                      static_cast<int>(q.integer(3)), q.integer(4), q.integer(5), q.real(6)});
  }
  const std::vector<ConvergenceRow> rows = convergence_rows(traces);
  merge_by_key(
      stored, rows, [](const ConvergenceRow& r) { return std::tie(r.step, r.part, r.solver, r.evaluations, r.screens); },
      [&](const ConvergenceRow* s, const ConvergenceRow* r) {
        const ConvergenceRow& at = s != nullptr ? *s : *r;
        const std::string name = fmt::format("convergence[step={}].part[{}].solver[{}].at[{}+{}].", at.step, at.part,
                                             at.solver, at.evaluations, at.screens);
        add(name + "best_f", s != nullptr ? s->best_f : null_value, r != nullptr ? r->best_f : null_value);
        add(name + "dimension", s != nullptr ? s->dimension : null_value, r != nullptr ? r->dimension : null_value);
      });
  add("convergence.count", static_cast<double>(stored.size()), static_cast<double>(rows.size()));
}

// The plugin builds that made runs of `algorithm`, as the database recorded them.
std::vector<PluginId> recorded_plugins(sql::Database& db, const std::string& algorithm) {
  std::vector<PluginId> out;
  if (!sql::has_table(db, "plugin_runs")) return out;
  sql::Statement q(db,
                   "SELECT p.plugin, p.version, p.sha256 FROM plugin_runs p JOIN tasks t ON t.task_id = p.task_id "
                   "JOIN variants v ON v.variant = t.variant WHERE v.algorithm = ? GROUP BY p.sha256 "
                   "ORDER BY min(p.task_id)");
  q.bind(1, algorithm);
  while (q.step()) out.push_back(PluginId{q.text(0), q.text(1), q.text(2)});
  return out;
}

}  // namespace

ExperimentSpec stored_spec(sql::Database& db) {
  require_algorithms(db, "replay");
  sql::Statement q(db, "SELECT spec_text, spec_hash, name FROM experiment WHERE id = 1");
  if (!q.step()) throw Error(fmt::format("replay: {} holds no experiment", db.path()));
  ExperimentSpec spec = parse_spec(q.text(0), fmt::format("{} (its stored spec)", db.path()));
  // Stored before numerics 2 became the default, a spec naming no numerics ran at 1.
  if (spec.hash != q.text(1) && !spec.numerics_given) {
    ExperimentSpec legacy = at_numerics(spec, Numerics::v1);
    if (legacy.hash == q.text(1)) spec = std::move(legacy);
  }
  if (spec.hash != q.text(1)) {
    throw Error(fmt::format("replay: {} was made by spec '{}' with hash {}; this build expands it to hash {} (code or "
                            "defaults changed since), so its runs are not this build's to reproduce",
                            db.path(), q.text(2), q.text(1), spec.hash));
  }
  return spec;
}

void require_algorithms(sql::Database& db, const std::string& command) {
  std::vector<std::string> missing;
  bool python = false;  // a missing algorithm was registered from Python
  sql::Statement q(db, "SELECT algorithm FROM variants GROUP BY algorithm ORDER BY min(variant)");
  while (q.step()) {
    const std::string algorithm = q.text(0);
    const std::vector<PluginId> made_by = recorded_plugins(db, algorithm);
    const AlgorithmInfo* here = nullptr;
    for (const AlgorithmInfo& a : algorithms()) {
      if (a.name == algorithm) here = &a;
    }
    if (here == nullptr) {
      python = python || (!made_by.empty() && made_by.front().name.rfind("python:", 0) == 0);
      missing.push_back(made_by.empty()
                            ? fmt::format("algorithm '{}', which is not registered here (a plugin's?)", algorithm)
                            : fmt::format("plugin '{}' {} (sha256 {}) for algorithm '{}'", made_by.front().name,
                                          made_by.front().version, made_by.front().sha256, algorithm));
      continue;
    }
    for (const PluginId& p : made_by) {
      if (p.sha256 == here->plugin.sha256) continue;
      fmt::print(stderr, "{}: note: '{}' here is {} (sha256 {}); some of {}'s runs of it were made by {} {} (sha256 {})\n",
                 command, algorithm, here->origin(), here->plugin.empty() ? "-" : here->plugin.sha256, db.path(),
                 p.name, p.version, p.sha256);
    }
  }
  if (missing.empty()) return;
  std::string all;
  for (const std::string& m : missing) all += (all.empty() ? "" : "; ") + m;
  throw Error(fmt::format("{}: {} needs {}; load it with --plugin PATH{}", command, db.path(), all,
                          python ? "; a python: one is registered by its file: python3 -m swarmbench --load FILE.py "
                                   + command + " ... (docs/python.md)"
                                 : ""));
}

std::size_t ReplayReport::differing() const {
  std::size_t n = 0;
  for (const auto& v : values) n += v.equal ? 0 : 1;
  return n;
}

ReplayReport replay_task(sql::Database& db, std::size_t task_id) {
  const ExperimentSpec spec = stored_spec(db);
  if (task_id >= spec.task_count()) {
    throw Error(fmt::format("replay: task {} is out of range; allowed [0, {}]", task_id, spec.task_count() - 1));
  }
  const auto id = static_cast<std::int64_t>(task_id);
  ReplayReport rep;
  rep.task_id = task_id;
  const Task task = spec.task(task_id);
  rep.label = fmt::format("{}, {}, run {}", spec.condition(task.condition).label,
                          spec.variant(task.variant).label, task.run);
  const std::string run_columns = column_list(run_table("runs").reproducible_columns());
  sql::Statement run(db, "SELECT " + run_columns + " FROM runs WHERE task_id = ?");
  run.bind(1, id);
  if (!run.step()) {
    throw Error(fmt::format("replay: task {} has no stored run in {}; run its spec again to finish it", task_id,
                            db.path()));
  }
  rep.result = run_task(spec, task_id, /*trajectories=*/true);
  auto add = [&rep](std::string name, double stored, double replayed) {
    rep.values.push_back({std::move(name), stored, replayed, same_bits(stored, replayed), false, {}, {}});
  };
  // The stored seeds against the ones the run derived: a task row whose seed was edited
  // would otherwise label runs with seeds that did not make them.
  const auto add_text = [&rep](std::string name, std::string stored, std::string replayed) {
    const bool equal = stored == replayed;
    rep.values.push_back({std::move(name), null_value, null_value, equal, true, std::move(stored), std::move(replayed)});
  };
  {
    sql::Statement seeds(db, "SELECT world_seed, optimizer_seed FROM tasks WHERE task_id = ?");
    seeds.bind(1, id);
    const bool have = seeds.step();
    const auto stored = [&](int c) { return !have ? std::string("(no task row)") : seeds.is_null(c) ? "NULL" : seeds.text(c); };
    add_text("tasks.world_seed", stored(0), fmt::format("{:016x}", rep.result.world_seed));
    add_text("tasks.optimizer_seed", stored(1), fmt::format("{:016x}", rep.result.optimizer_seed));
    sql::Statement master(db, "SELECT master_seed FROM experiment WHERE id = 1");
    add_text("experiment.master_seed", master.step() && !master.is_null(0) ? master.text(0) : "NULL",
             std::to_string(spec.master_seed));
  }
  const auto replayed_runs = reproducible_run_values(rep.result);
  for (int c = 0; c < static_cast<int>(replayed_runs.size()); ++c) {
    add("runs." + replayed_runs[static_cast<std::size_t>(c)].first, column_value(run, c),
        replayed_runs[static_cast<std::size_t>(c)].second);
  }

  for (const char* table : {"robots", "steps"}) compare_rows(db, run_table(table), id, rep.result, add);

  // Rows in either table mean the task was stored with trajectories (it may have had no
  // collisions); a task stored without them compares as above.
  const std::vector<TrajectoryRow> stored_rows = stored_trajectory(db, id);
  const std::vector<CollisionRow> stored_events = stored_collisions(db, id);
  rep.trajectories = !stored_rows.empty() || !stored_events.empty();
  if (rep.trajectories) compare_trajectory(stored_rows, stored_events, *rep.result.recording, add);
  rep.convergence = spec.convergence_every > 0;
  if (rep.convergence) compare_convergence(db, id, rep.result.convergence, add);
  return rep;
}

}  // namespace swarmbench
