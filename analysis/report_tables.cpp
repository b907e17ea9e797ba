#include "analysis/report_tables.hpp"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "analysis/cell_means.hpp"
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

namespace {

std::string summary_caption(const RunSet& s, bool paper) {
  return fmt::format("{}: per condition and algorithm, the mean over runs with a 95% bootstrap interval; "
                     "last capture: steps to the team's last capture, censored at H; robot capture: the mean "
                     "robot's capture step, censored at H; move / v: a robot's path length over the steps it "
                     "moved and v (1: every move full length), mean over robots; "
                     "TPD below ideal: the share of TPD from robots whose path was shorter than the ideal pursuer's; "
                     "collisions per run by kind; costs per planning step{}",
                     s.experiment, paper ? "; * marks the lowest of a condition, ours and the paper's" : "");
}

// One cell's row, its mean ATPD marked when it is the condition's lowest (`best`).
std::vector<std::string> summary_row(const RunSet& s, std::size_t c, std::size_t v, const CellRuns& cell, bool paper,
                                     double best) {
  std::vector<double> tpd, per_robot, autd;
  for (const RunRecord* r : cell.runs) {
    tpd.push_back(r->tpd);
    per_robot.push_back(metric_value(*r, Metric::atpd_per_robot));
    autd.push_back(r->autd);
  }
  const RunTotals& t = cell.totals;
  const std::uint64_t seed = 1 + c * s.variants.size() + v;  // fixed per cell: the same report every time
  const stats::Interval atpd = stats::bootstrap_mean(tpd, 0.95, 2000, seed);
  return {s.conditions[c].label, s.variants[v], std::to_string(t.runs),
          with_ci(atpd) + (paper && atpd.estimate == best ? " *" : ""),
          with_ci(stats::bootstrap_mean(per_robot, 0.95, 2000, seed)), with_ci(stats::bootstrap_mean(autd, 0.95, 2000, seed)),
          cell_fixed(t.mean(t.capture_time), 1), cell_fixed(t.mean(t.robot_capture_time), 1),
          cell_fixed(t.mean(t.move_per_v), 3), fmt::format("{:.0f}%", t.mean(100.0 * t.success)),
          t.tpd > 0 ? fmt::format("{:.1f}%", 100.0 * t.tpd_below_ideal / t.tpd) : "-", cell_fixed(t.mean(t.box_blocked)),
          cell_fixed(t.mean(t.box_swept)), cell_fixed(t.mean(t.robot_collisions)), cell_fixed(t.mean(t.wall)),
          cell_fixed(t.per_step(t.evaluations), 1), cell_fixed(t.per_step(t.screens), 1),
          cell_fixed(t.per_step(1e3 * t.cpu_seconds), 3)};
}

}  // namespace

TextTable summary_table(const RunSet& s) {
  const bool paper = is_table1_experiment(s);
  TextTable t;
  t.caption = summary_caption(s, paper);
  t.header = {"condition", "algorithm", "runs", "ATPD", "ATPD per robot", "AUTD", "last capture", "robot capture",
              "move / v", "success", "TPD below ideal",
              "box blocked", "box swept", "robot", "wall", "evaluations", "screen calls", "CPU ms"};
  if (paper) t.header.insert(t.header.end(), {"paper ATPD", "paper AUTD"});
  const std::vector<std::vector<CellRuns>> cells = cells_of(s);
  for (std::size_t c = 0; c < s.conditions.size(); ++c) {
    // The lowest mean ATPD of the condition, ours and the paper's, for the marks.
    double best = INFINITY;
    double best_paper = INFINITY;
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
      const RunTotals& totals = cells[c][v].totals;
      if (totals.runs == 0) continue;
      best = std::min(best, totals.mean(totals.tpd));
      if (paper) best_paper = std::min(best_paper, paper_value(s.conditions[c].problem, s.variants[v], true));
    }
    for (std::size_t v = 0; v < s.variants.size(); ++v) {
      if (cells[c][v].totals.runs == 0) continue;
      std::vector<std::string> row = summary_row(s, c, v, cells[c][v], paper, best);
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
