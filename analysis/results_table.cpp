#include "analysis/results_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "analysis/paper_table1.hpp"
#include "analysis/run_records.hpp"

namespace swarmbench {

std::string label_without_problem(const std::string& label) {
  return label_without(label, {"problem="}, "all problems");
}

ResultsTable load_results_table(sql::Database& db) {
  ResultsTable t;
  const RunSet layout = load_layout(db);
  t.experiment = layout.experiment;
  t.runs_per_cell = layout.runs_per_cell;
  for (const ConditionInfo& c : layout.conditions) t.rows.push_back({c.label, c.problem, c.robots, c.obstacles});
  t.variants = layout.variants;
  t.cells.assign(t.rows.size(), std::vector<Cell>(t.variants.size()));
  t.failed = load_failures(db).size();
  sql::Statement q(db,
                   "SELECT tasks.condition, tasks.variant, count(*), avg(runs.tpd), avg(runs.autd), avg(runs.success), "
                   "avg(runs.collisions_obstacle + runs.collisions_robot + runs.collisions_wall), total(runs.steps), total(runs.evaluations), "
                   "total(runs.screen_calls), total(runs.planning_cpu_seconds) FROM runs JOIN tasks USING (task_id) "
                   "GROUP BY tasks.condition, tasks.variant");
  while (q.step()) {
    Cell& c = t.cells.at(static_cast<std::size_t>(q.integer(0))).at(static_cast<std::size_t>(q.integer(1)));
    c.runs = static_cast<int>(q.integer(2));
    c.atpd = q.real(3);
    c.autd = q.real(4);
    c.success = q.real(5);
    c.collisions = q.real(6);
    c.steps = q.real(7);
    c.evaluations = q.real(8);
    c.screens = q.real(9);
    c.cpu_seconds = q.real(10);
  }
  return t;
}

namespace {

void add_runs(Cell& into, const Cell& c) {
  const double n = into.runs + c.runs;
  if (n == 0) return;
  auto mean = [&](double a, double b) { return (a * into.runs + b * c.runs) / n; };
  into.atpd = mean(into.atpd, c.atpd);
  into.autd = mean(into.autd, c.autd);
  into.success = mean(into.success, c.success);
  into.collisions = mean(into.collisions, c.collisions);
  into.runs += c.runs;
  into.steps += c.steps;
  into.evaluations += c.evaluations;
  into.screens += c.screens;
  into.cpu_seconds += c.cpu_seconds;
}

}  // namespace

ResultsTable pool_over_problems(const ResultsTable& t) {
  ResultsTable out;
  out.experiment = t.experiment;
  out.runs_per_cell = t.runs_per_cell;
  out.failed = t.failed;
  out.variants = t.variants;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const std::string label = label_without_problem(t.rows[i].label);
    auto row = std::find_if(out.rows.begin(), out.rows.end(), [&](const auto& r) { return r.label == label; });
    if (row == out.rows.end()) {
      out.rows.push_back({label, 0, t.rows[i].robots, t.rows[i].obstacles});
      out.cells.emplace_back(t.variants.size());
      row = out.rows.end() - 1;
    }
    auto& cells = out.cells[static_cast<std::size_t>(row - out.rows.begin())];
    for (std::size_t j = 0; j < t.variants.size(); ++j) add_runs(cells[j], t.cells[i][j]);
  }
  return out;
}

namespace {

std::string number(const Cell& c, double v) { return c.runs > 0 ? fmt::format("{:.2f}", v) : "-"; }

}  // namespace

void print_results_table(const ResultsTable& t, std::ostream& out) {
  fmt::print(out,
             "{}: mean over runs (k = {} per condition); ATPD, AUTD, success rate, collisions per run; per planning "
             "step: evaluations of F, tabu-screen calls, thread CPU time\n",
             t.experiment, t.runs_per_cell);
  std::size_t label_width = 9;
  for (const auto& r : t.rows) label_width = std::max(label_width, r.label.size());
  std::size_t variant_width = 9;
  for (const auto& v : t.variants) variant_width = std::max(variant_width, v.size());
  fmt::print(out, "{:<{}}  {:<{}} {:>5} {:>10} {:>10} {:>8} {:>10} {:>8} {:>8} {:>8}\n", "condition", label_width,
             "algorithm", variant_width, "runs", "ATPD", "AUTD", "success", "collisions", "evals", "screens", "cpu ms");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (std::size_t j = 0; j < t.variants.size(); ++j) {
      const Cell& c = t.cells[i][j];
      fmt::print(out, "{:<{}}  {:<{}} {:>5} {:>10} {:>10} {:>8} {:>10} {:>8} {:>8} {:>8}\n",
                 j == 0 ? t.rows[i].label : "", label_width, t.variants[j], variant_width, c.runs, number(c, c.atpd),
                 number(c, c.autd), c.runs > 0 ? fmt::format("{:.0f}%", 100 * c.success) : "-",
                 number(c, c.collisions), number(c, c.per_step(c.evaluations)), number(c, c.per_step(c.screens)),
                 c.runs > 0 ? fmt::format("{:.3f}", 1e3 * c.per_step(c.cpu_seconds)) : "-");
    }
  }
  if (t.failed > 0) {
    fmt::print(out, "{} tasks failed and are in no cell; `swarmbench report` lists them, and rerunning retries them\n",
               t.failed);
  }
}

bool is_table1(const std::vector<int>& problems, const std::vector<std::string>& variants) {
  if (problems.size() != 25) return false;
  for (std::size_t i = 0; i < 25; ++i) {
    if (problems[i] != static_cast<int>(i) + 1) return false;
  }
  for (const char* a : paper_algorithms) {
    if (std::find(variants.begin(), variants.end(), a) == variants.end()) return false;
  }
  return true;
}

bool is_table1(const ResultsTable& t) {
  std::vector<int> problems;
  for (const auto& row : t.rows) problems.push_back(row.problem);
  return is_table1(problems, t.variants);
}

void print_table1_comparison(const ResultsTable& t, std::ostream& out) {
  std::array<std::size_t, 3> col{};
  for (std::size_t a = 0; a < 3; ++a) {
    col[a] = static_cast<std::size_t>(std::find(t.variants.begin(), t.variants.end(), paper_algorithms[a]) -
                                      t.variants.begin());
  }
  const auto& paper = paper_table1();
  fmt::print(out, "Table 1, ours (mean over k = {} runs) beside the paper's; lowest of each triple marked *\n",
             t.runs_per_cell);
  fmt::print(out, "{:>7} {:>3} {:>3} | {:^29} | {:^29} | {:^29} | {:^29}\n", "", "", "", "ATPD ours", "ATPD paper",
             "AUTD ours", "AUTD paper");
  fmt::print(out, "{:>7} {:>3} {:>3} |", "problem", "m", "n");
  for (int block = 0; block < 4; ++block) fmt::print(out, " {:>9}{:>10}{:>10} |", "hbmo-tabu", "aco", "pso");
  fmt::print(out, "\n");
  std::array<std::array<double, 3>, 4> sums{};
  std::array<std::array<int, 3>, 4> lowest{};
  int complete = 0;
  for (std::size_t p = 0; p < 25; ++p) {
    std::array<std::array<double, 3>, 4> v{};
    bool have = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const Cell& c = t.cells[p][col[a]];
      have = have && c.runs > 0;
      v[0][a] = c.atpd;
      v[1][a] = paper[p].atpd[a];
      v[2][a] = c.autd;
      v[3][a] = paper[p].autd[a];
    }
    fmt::print(out, "{:>7} {:>3} {:>3} |", p + 1, t.rows[p].obstacles, t.rows[p].robots);
    for (std::size_t b = 0; b < 4; ++b) {
      const bool ours = b % 2 == 0;
      const auto best = static_cast<std::size_t>(std::min_element(v[b].begin(), v[b].end()) - v[b].begin());
      for (std::size_t a = 0; a < 3; ++a) {
        const std::string s = ours && !have ? "-" : fmt::format("{:.2f}{}", v[b][a], a == best ? "*" : " ");
        fmt::print(out, "{:>10}", s);
      }
      fmt::print(out, " |");
      if (have || !ours) {
        for (std::size_t a = 0; a < 3; ++a) sums[b][a] += v[b][a];
        lowest[b][best] += 1;
      }
    }
    complete += have ? 1 : 0;
    fmt::print(out, "\n");
  }
  fmt::print(out, "{:>15} |", "average");
  for (std::size_t b = 0; b < 4; ++b) {
    const double n = b % 2 == 0 ? complete : 25;
    for (std::size_t a = 0; a < 3; ++a) fmt::print(out, "{:>10}", n > 0 ? fmt::format("{:.2f} ", sums[b][a] / n) : "- ");
    fmt::print(out, " |");
  }
  fmt::print(out, "\n{:>15} |", "lowest in");
  for (std::size_t b = 0; b < 4; ++b) {
    for (std::size_t a = 0; a < 3; ++a) fmt::print(out, "{:>10}", fmt::format("{} ", lowest[b][a]));
    fmt::print(out, " |");
  }
  fmt::print(out, "\n");
  if (complete < 25) fmt::print(out, "({} of 25 problems have all three algorithms' runs; averages are over those)\n", complete);
  fmt::print(out,
             "Claims C1/C2 (hbmo-tabu lowest ATPD / AUTD): ours in {} and {} of {} problems, the paper's in {} and {} "
             "of 25.\nThese are means only; `swarmbench report DB -o DIR` gives each claim a verdict with its test, "
             "p-value and effect size.\n",
             lowest[0][0], lowest[2][0], complete, lowest[1][0], lowest[3][0]);
}

}  // namespace swarmbench
