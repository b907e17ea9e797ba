// `replay`: re-runs stored tasks from their database's own spec and compares every
// reproducible value bit for bit (experiments/replay.hpp).
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "analysis/episode_svg.hpp"
#include "analysis/trajectory_csv.hpp"
#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "experiments/replay.hpp"
#include "experiments/store.hpp"

namespace swarmbench::cli {
namespace {

struct ReplayFlags {
  std::string db;
  std::string task_text;  // as given: an error shows it so, never clamped or wrapped
  std::size_t task = 0;
  bool all = false;
  std::string trajectory;
  std::string svg;
};

// NaN stands for NULL, or for a row one side lacks.
std::string shown_value(double v) { return std::isnan(v) ? "NULL" : fmt::format("{}", v); }

// One task: every run value, and any other value that differs.
std::size_t replay_one(sql::Database& db, const ReplayFlags& f) {
  std::unique_ptr<AtomicFile> trajectory_out;
  std::unique_ptr<AtomicFile> svg_out;
  if (!f.trajectory.empty()) trajectory_out = std::make_unique<AtomicFile>(f.trajectory, "--trajectory", database_files(f.db));
  if (!f.svg.empty()) {
    if (f.svg == f.trajectory) throw Error(fmt::format("--svg: {} is already another output of this run", f.svg));
    svg_out = std::make_unique<AtomicFile>(f.svg, "--svg", database_files(f.db));
  }
  const ReplayReport rep = replay_task(db, f.task);
  fmt::print("swarmbench replay: task {} of {} ({})\n", rep.task_id, db.path(), rep.label);
  const auto shown = [](const ReplayedValue& v) { return v.name.rfind("runs.", 0) == 0 || v.text || !v.equal; };
  std::size_t width = 28;  // the longest name shown: trajectory and collision names are long
  for (const ReplayedValue& v : rep.values) width = shown(v) ? std::max(width, v.name.size()) : width;
  fmt::print("  {:<{}} {:>24} {:>24}\n", "value", width, "stored", "replayed");
  for (const ReplayedValue& v : rep.values) {
    if (!shown(v)) continue;
    fmt::print("  {:<{}} {:>24} {:>24}  {}\n", v.name, width, v.text ? v.stored_text : shown_value(v.stored),
               v.text ? v.replayed_text : shown_value(v.replayed), v.equal ? "equal" : "DIFFERS");
  }
  const std::size_t differ = rep.differing();
  fmt::print("  {} of {} values bitwise equal (runs, every robot, every step{})\n", rep.values.size() - differ,
             rep.values.size(), rep.trajectories ? ", every trajectory value and collision" : "");
  const Recording& rec = *rep.result.recording;
  if (trajectory_out) {
    write_trajectory_csv(rec, trajectory_out->stream());
    trajectory_out->commit();
  }
  if (svg_out) {
    write_episode_svg(rec, rep.result.metrics, fmt::format("swarmbench replay: task {} ({})", rep.task_id, rep.label),
                      svg_out->stream());
    svg_out->commit();
  }
  return differ;
}

// Every stored task: one line each.
std::size_t replay_all(sql::Database& db) {
  std::vector<std::size_t> ids;
  {
    sql::Statement q(db, "SELECT task_id FROM runs ORDER BY task_id");
    while (q.step()) ids.push_back(static_cast<std::size_t>(q.integer(0)));
  }
  std::size_t differ = 0;
  std::size_t values = 0;
  for (const std::size_t id : ids) {
    const ReplayReport rep = replay_task(db, id);
    values += rep.values.size();
    differ += rep.differing();
    fmt::print("  task {:>6}  {:<48} {}\n", id, rep.label,
               rep.differing() == 0 ? "equal" : fmt::format("{} values DIFFER", rep.differing()));
    std::fflush(stdout);
  }
  fmt::print("swarmbench replay: {} tasks, {} of {} values bitwise equal\n", ids.size(), values - differ, values);
  return differ;
}

// The task id as given; a negative, overflowing or out-of-range one is refused with the
// text the user typed and the database's range.
std::size_t task_id(sql::Database& db, const std::string& text) {
  std::int64_t tasks = 0;
  {
    sql::Statement q(db, "SELECT count(*) FROM tasks");
    if (q.step()) tasks = q.integer(0);
  }
  const std::string range = tasks > 0 ? fmt::format("allowed [0, {}]", tasks - 1) : "it has no tasks";
  const std::string digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? text.substr(1) : text;
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
    throw Error(fmt::format("replay: task '{}' is not a task id (a whole number); {}", text, range));
  }
  std::uint64_t id = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), id);
  const bool negative = text[0] == '-' && id != 0;
  if (ec != std::errc() || end != digits.data() + digits.size() || negative ||
      id >= static_cast<std::uint64_t>(tasks)) {
    throw Error(fmt::format("replay: task {} is out of range; {} (the tasks of {})", text, range, db.path()));
  }
  return static_cast<std::size_t>(id);
}

}  // namespace

void add_replay(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ReplayFlags>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Re-run stored tasks from the database's spec and compare every stored value bit for bit");
  add_plugin_option(sub);
  sub->add_option("db", f->db, "Results database")->required();
  auto* task = sub->add_option("task", f->task_text, "Task id (export's task_id)");
  auto* all = sub->add_flag("--all", f->all, "Replay every stored task");
  task->excludes(all);
  sub->add_option("--trajectory", f->trajectory, "Write the replayed run's frames as CSV (one task)")->excludes(all);
  sub->add_option("--svg", f->svg, "Draw the replayed run (one task)")->excludes(all);
  sub->callback([f, task, &exit_code] {
    if (!f->all && task->count() == 0) throw Error("replay: give a task id or --all");
    sql::Database db = open_results(f->db);
    if (!f->all) f->task = task_id(db, f->task_text);
    const std::size_t differ = f->all ? replay_all(db) : replay_one(db, *f);
    if (differ > 0) throw Error(fmt::format("replay: {} values differ from the stored run", differ));
    exit_code = 0;
  });
}

}  // namespace swarmbench::cli
