#include "analysis/report_tables.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/paper_table1.hpp"
#include "analysis/results_table.hpp"
#include "analysis/statistics.hpp"

namespace swarmbench {
namespace {

std::string with_ci(const stats::Interval& i) { return fmt::format("{:.2f} [{:.2f}, {:.2f}]", i.estimate, i.lo, i.hi); }

// The paper's Table 1 value of (problem, algorithm), or NaN.
double paper_value(int problem, const std::string& algorithm, bool atpd) {
  for (const PaperRow& row : paper_table1()) {
    if (row.problem != problem) continue;
    for (std::size_t a = 0; a < paper_algorithms.size(); ++a) {
      if (algorithm == paper_algorithms[a]) return atpd ? row.atpd[a] : row.autd[a];
    }
  }
  return std::nan("");
}

// The rule of `swarmbench table`: the paper's 25 problems with its three algorithms.
bool is_table1_experiment(const RunSet& s) {
  std::vector<int> problems;
  for (const ConditionInfo& c : s.conditions) problems.push_back(c.problem);
  return is_table1(problems, s.variants);
}

}  // namespace

TextTable summary_table(const RunSet& s) {
  const bool paper = is_table1_experiment(s);
  TextTable t;
  t.caption = fmt::format("{}: per condition and algorithm, the mean over runs with a 95% bootstrap interval; "
                          "last capture: steps to the team's last capture, censored at H; robot capture: the mean "
                          "robot's capture step, censored at H; move / v: a robot's path length over the steps it "
                          "moved and v (1: every move full length), mean over robots; "
                          "TPD below ideal: the share of TPD from robots whose path was shorter than the ideal pursuer's; "
                          "collisions per run by kind; costs per planning step{}",
                          s.experiment, paper ? "; * marks the lowest of a condition, ours and the paper's" : "");
  t.header = {"condition", "algorithm", "runs", "ATPD", "ATPD per robot", "AUTD", "last capture", "robot capture",
              "move / v", "success", "TPD below ideal",
              "box blocked", "box swept", "robot", "wall", "evaluations", "screen calls", "CPU ms"};
  if (paper) t.header.insert(t.header.end(), {"paper ATPD", "paper AUTD"});
  std::map<std::pair<std::size_t, std::size_t>, std::vector<const RunRecord*>> cells;
  for (const RunRecord& r : s.runs) cells[{r.condition, r.variant}].push_back(&r);
  for (std::size_t c = 0; c < s.conditions.size(); ++c) {
    // The lowest mean ATPD of the condition, ours and the paper's, for the marks.
    double best = INFINITY;
    double best_paper = INFINITY;
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
      const auto it = cells.find({c, v});
      if (it == cells.end()) continue;
      double sum = 0.0;
      for (const RunRecord* r : it->second) sum += r->tpd;
      best = std::min(best, sum / static_cast<double>(it->second.size()));
      if (paper) best_paper = std::min(best_paper, paper_value(s.conditions[c].problem, s.variants[v], true));
    }
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
      const auto it = cells.find({c, v});
      if (it == cells.end()) continue;
      const auto& runs = it->second;
      std::vector<double> tpd, per_robot, autd;
      double success = 0, blocked = 0, swept = 0, robot = 0, wall = 0, steps = 0, evals = 0, screens = 0, cpu = 0;
      double tpd_sum = 0, below = 0, last_capture = 0, robot_capture = 0, move = 0;
      for (const RunRecord* r : runs) {
        tpd.push_back(r->tpd);
        per_robot.push_back(metric_value(*r, Metric::atpd_per_robot));
        autd.push_back(r->autd);
        success += r->success ? 1 : 0;
        tpd_sum += r->tpd;
        below += r->tpd_below_ideal;
        last_capture += r->capture_time;
        robot_capture += r->robot_capture_time;
        move += r->move_per_v;
        blocked += r->box_blocked;
        swept += r->box_swept;
        robot += r->robot_collisions;
        wall += r->wall;
        steps += r->steps;
        evals += r->evaluations;
        screens += r->screens;
        cpu += r->cpu_seconds;
      }
      const auto n = static_cast<double>(runs.size());
      const std::uint64_t seed = 1 + c * s.variants.size() + v;  // fixed per cell: the same report every time
      const stats::Interval atpd = stats::bootstrap_mean(tpd, 0.95, 2000, seed);
      std::vector<std::string> row{s.conditions[c].label, s.variants[v], std::to_string(runs.size()),
                                   with_ci(atpd) + (paper && atpd.estimate == best ? " *" : ""),
                                   with_ci(stats::bootstrap_mean(per_robot, 0.95, 2000, seed)),
                                   with_ci(stats::bootstrap_mean(autd, 0.95, 2000, seed)),
                                   cell_fixed(last_capture / n, 1), cell_fixed(robot_capture / n, 1),
                                   cell_fixed(move / n, 3),
                                   fmt::format("{:.0f}%", 100.0 * success / n),
                                   tpd_sum > 0 ? fmt::format("{:.1f}%", 100.0 * below / tpd_sum) : "-", cell_fixed(blocked / n),
                                   cell_fixed(swept / n),
                                   cell_fixed(robot / n), cell_fixed(wall / n), cell_fixed(steps > 0 ? evals / steps : 0.0, 1),
                                   cell_fixed(steps > 0 ? screens / steps : 0.0, 1),
                                   cell_fixed(steps > 0 ? 1e3 * cpu / steps : 0.0, 3)};
      if (paper) {
        const double pa = paper_value(s.conditions[c].problem, s.variants[v], true);
        row.push_back(cell_fixed(pa) + (pa == best_paper ? " *" : ""));
        row.push_back(cell_fixed(paper_value(s.conditions[c].problem, s.variants[v], false)));
      }
      t.rows.push_back(std::move(row));
    }
  }
  return t;
}

TextTable failures_table(const RunSet& s) {
  TextTable t;
  t.caption = s.failures.empty()
                  ? fmt::format("{}: no task failed", s.experiment)
                  : fmt::format("{}: {} tasks failed; rerunning the same command retries them", s.experiment,
                                s.failures.size());
  t.header = {"task", "condition", "algorithm", "run", "failed (UTC)", "message"};
  for (const FailedTask& f : s.failures) {
    t.rows.push_back({std::to_string(f.task), s.conditions.at(f.condition).label, s.variants.at(f.variant),
                      std::to_string(f.run), f.failed_utc, f.message});
  }
  return t;
}

// Where every run came from: seeds, parameters, code version, host, compiler, plugin.
TextTable provenance_table(const RunSet& s, sql::Database& db) {
  TextTable t;
  t.caption = fmt::format("{}: provenance of every run", s.experiment);
  t.header = {"task", "condition", "algorithm", "run", "world seed", "optimizer seed", "parameters", "version",
              "commit", "compiler", "build", "host", "finished (UTC)", "plugin"};
  // A database written before plugins (or only read since) may lack plugin_runs.
  const bool plugins = sql::has_table(db, "plugin_runs");
  const std::string plugin = plugins ? "coalesce(p.plugin || ' ' || p.version || ' (sha256 ' || p.sha256 || ')', '-')" : "'-'";
  const std::string join = plugins ? "LEFT JOIN plugin_runs p USING (task_id) " : "";
  sql::Statement q(db,
                   "SELECT task_id, conditions.label, variants.label, tasks.run, world_seed, optimizer_seed, "
                   "params_json, swarmbench_version, git_describe, compiler, build_type, host, finished_utc, " + plugin +
                       " FROM runs JOIN tasks USING (task_id) JOIN conditions USING (condition) JOIN variants USING "
                       "(variant) " + join + "ORDER BY task_id");
  while (q.step()) {
    std::vector<std::string> row;
    for (int c = 0; c < 14; ++c) row.push_back(c == 0 || c == 3 ? std::to_string(q.integer(c)) : q.text(c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace swarmbench
