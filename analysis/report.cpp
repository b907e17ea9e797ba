#include "analysis/report.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "analysis/claims.hpp"
#include "analysis/figures.hpp"
#include "analysis/paper_table1.hpp"
#include "analysis/results_table.hpp"
#include "analysis/text_table.hpp"
#include "analysis/verdict_tables.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "experiments/replay.hpp"
#include "experiments/store.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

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

TextTable summary_table(const RunSet& s) {
  const bool paper = is_table1_experiment(s);
  TextTable t;
  t.caption = fmt::format("{}: per condition and algorithm, the mean over runs with a 95% bootstrap interval; "
                          "TPD below ideal: the share of TPD from robots whose path was shorter than the ideal pursuer's; "
                          "collisions per run by kind; costs per planning step{}",
                          s.experiment, paper ? "; * marks the lowest of a condition, ours and the paper's" : "");
  t.header = {"condition", "algorithm", "runs", "ATPD", "ATPD per robot", "AUTD", "success", "TPD below ideal",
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
      double tpd_sum = 0, below = 0;
      for (const RunRecord* r : runs) {
        tpd.push_back(r->tpd);
        per_robot.push_back(metric_value(*r, Metric::atpd_per_robot));
        autd.push_back(r->autd);
        success += r->success ? 1 : 0;
        tpd_sum += r->tpd;
        below += r->tpd_below_ideal;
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

struct Written {
  std::vector<std::string> files;
  std::vector<fs::path> inputs;  // the databases: never a target
};

void write_file(const fs::path& path, const std::string& text, Written& w) {
  AtomicFile f(path, "--output", w.inputs);
  f.stream() << text;
  f.commit();
  w.files.push_back(path.string());
}

template <typename Write>
std::string render(const TextTable& t, Write write) {
  std::ostringstream s;
  (t.*write)(s);
  return s.str();
}

// One database, read whole before anything is written.
struct Input {
  std::string path;
  sql::Database db;
  std::map<long long, StepCurve> curves;  // read once, for the runs' t50 and the figures
  RunSet runs;
};

// Writes the whole report into `stage`; its warnings name the files as they will be in `dir`.
ReportSummary write_staged(std::vector<Input>& inputs, const fs::path& stage, const std::string& dir,
                           const VerdictSettings& settings, Written& w) {
  ReportSummary summary;
  std::map<std::string, int> seen;
  std::ostringstream index;
  std::ostringstream html;
  index << "# swarmbench report\n\n";
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>swarmbench report</title>\n"
       << "<style>body{font-family:sans-serif;margin:2em;max-width:90em}table{border-collapse:collapse;margin:1em 0;"
          "font-size:0.85em}caption{text-align:left;font-weight:bold;padding:0.3em 0}th,td{border:1px solid #bbb;"
          "padding:0.2em 0.5em}td.n{text-align:right;font-variant-numeric:tabular-nums}th{background:#eee}"
          "figure{display:inline-block;margin:1em}img{max-width:45em;border:1px solid #ddd}</style></head><body>\n"
       << "<h1>swarmbench report</h1>\n";
  for (Input& in : inputs) {
    const RunSet& s = in.runs;
    const int copies = seen[s.experiment]++;
    const std::string name = copies == 0 ? s.experiment : fmt::format("{}-{}", s.experiment, copies + 1);
    const fs::path folder = stage / name;
    fs::create_directories(folder);
    const std::vector<std::pair<std::string, TextTable>> tables{{"claims", claims_table(s, settings)},
                                                                 {"summary", summary_table(s)},
                                                                 {"comparisons", comparisons_table(s, settings)},
                                                                 {"ranks", ranks_table(s, settings)},
                                                                 {"failures", failures_table(s)},
                                                                 {"provenance", provenance_table(s, in.db)}};
    const std::vector<FigureFile> figures = draw_figures(s, in.curves, in.db, folder, w.inputs, w.files,
                                                               summary.warnings);
    std::ostringstream page;
    const std::size_t missing = s.tasks - s.runs.size() - s.failures.size();
    std::string from = fmt::format("From {}: {} of {} tasks stored, {} failed, {} not run yet; {} conditions, {} algorithms.",
                                   in.path, s.runs.size(), s.tasks, s.failures.size(), missing,
                                   s.conditions.size(), s.variants.size());
    if (!s.failures.empty() || missing > 0) {
      from += " Failed and missing tasks leave their (condition, run) blocks incomplete; every paired comparison, "
              "rank test and claim leaves those blocks out (failures lists the failed tasks).";
      summary.warnings.push_back(fmt::format("{}: {} of {} tasks failed and {} not run yet; see {}", s.experiment,
                                             s.failures.size(), s.tasks, missing, (fs::path(dir) / name / "failures.md").string()));
    }
    page << "# " << s.experiment << "\n\n" << from << "\n";
    html << "<section id=\"" << html_escape(name) << "\">\n<h2>" << html_escape(s.experiment) << "</h2>\n<p>"
         << html_escape(from) << "</p>\n";
    for (const auto& [stem, table] : tables) {
      write_file(folder / (stem + ".md"), render(table, &TextTable::write_markdown), w);
      write_file(folder / (stem + ".csv"), render(table, &TextTable::write_csv), w);
      write_file(folder / (stem + ".tex"), render(table, &TextTable::write_latex), w);
      page << "\n## " << stem << "\n\n" << render(table, &TextTable::write_markdown);
      html << "<h3 id=\"" << html_escape(name + "-" + stem) << "\">" << html_escape(stem) << "</h3>\n"
           << render(table, &TextTable::write_html);
      if (stem == "claims") {
        for (const FigureFile& f : figures) {
          page << "\n![" << f.caption << "](" << f.stem << ".svg)\n";
          html << "<figure><img src=\"" << html_escape(name + "/" + f.stem) << ".svg\" alt=\"" << html_escape(f.caption)
               << "\"><figcaption>" << html_escape(f.caption) << " (data: " << html_escape(f.stem)
               << ".dat, script: " << html_escape(f.stem) << ".gp)</figcaption></figure>\n";
        }
      }
    }
    write_file(folder / "index.md", page.str(), w);
    index << "- [" << name << "](" << name << "/index.md): " << in.path << "\n";
    html << "</section>\n";
  }
  html << "</body></html>\n";
  write_file(stage / "index.md", index.str(), w);
  write_file(stage / "index.html", html.str(), w);
  summary.files = std::move(w.files);
  return summary;
}


// Moves every staged file to its place under `dir`, after checking that none of them
// would replace an input.
std::vector<std::string> publish(const std::vector<std::string>& staged, const fs::path& stage, const fs::path& dir,
                                 const std::vector<fs::path>& inputs) {
  std::vector<std::pair<fs::path, fs::path>> moves;
  for (const std::string& f : staged) {
    const fs::path target = dir / fs::relative(f, stage);
    for (const fs::path& in : inputs) {
      std::error_code ec;
      if (fs::equivalent(target, in, ec)) {
        throw Error(fmt::format("--output: {} is an input of the report; refusing to replace it", target.string()));
      }
    }
    moves.emplace_back(f, target);
  }
  std::vector<std::string> out;
  for (const auto& [from, to] : moves) {
    fs::create_directories(to.parent_path());
    fs::rename(from, to);
    out.push_back(to.string());
  }
  return out;
}

}  // namespace

void print_claims(const std::string& database, const VerdictSettings& settings, std::ostream& out) {
  sql::Database db = open_results(database);
  const RunSet s = load_runs(db);
  TextTable t;
  t.header = {"claim", "", "conditions", "against", "verdict", "claim verdict", "effect [95% CI]", "p (Holm)", "note"};
  for (const ClaimResult& c : judge_claims(s, settings)) {
    const double p_holm = c.paired ? c.paired->p_holm : c.trend ? c.trend->p_holm : NAN;
    t.rows.push_back({c.id, c.claim, c.group, c.rival.empty() ? "-" : c.rival, verdict_name(c.verdict),
                      verdict_name(c.claim_verdict), c.verdict == Verdict::not_tested ? c.test : c.effect,
                      cell_sci(p_holm), c.note.empty() ? "-" : c.note});
  }
  out << fmt::format("{}: the paper's claims ({} runs; protocol section 7: alpha = {} two-sided, margin {}%, Holm over "
                     "every claim row; tests, intervals and power: swarmbench report)\n\n",
                     s.experiment, s.runs.size(), settings.alpha, 100.0 * settings.margin);
  t.write_markdown(out);
}

ReportSummary write_report(const std::vector<std::string>& databases, const std::string& dir,
                           const VerdictSettings& settings) {
  validate(settings);
  if (databases.empty()) throw Error("report: no database given");
  // Everything is read first, so a bad database writes nothing.
  std::vector<Input> inputs;
  Written w;
  for (const std::string& path : databases) {
    for (const auto& f : database_files(path)) w.inputs.push_back(f);
    Input& in = inputs.emplace_back(Input{path, open_results(path), {}, {}});
    require_algorithms(in.db, "report");  // Figure 5 replays a run: never left out for want of a plugin
    in.curves = load_step_curves(in.db);
    in.runs = load_runs(in.db, in.curves);
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw Error(fmt::format("--output: cannot create {}: {}", dir, error ? error.message() : "not a directory"));
  }
  // The report is made in a hidden folder beside its place and moved there whole, so a
  // failure (gnuplot, a full disk) leaves the folder as it was.
  const fs::path stage = fs::path(dir) / fmt::format(".swarmbench-report-{}", ::getpid());
  fs::remove_all(stage, error);
  try {
    fs::create_directories(stage);
    ReportSummary summary = write_staged(inputs, stage, dir, settings, w);
    summary.files = publish(summary.files, stage, dir, w.inputs);
    fs::remove_all(stage);
    return summary;
  } catch (...) {
    fs::remove_all(stage, error);
    throw;
  }
}

}  // namespace swarmbench
