#pragma once
// Every stored run of a results database, one record each, with its condition and
// variant: what the report's tables and tests are computed from.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/sqlite.hpp"

namespace swarmbench {

struct RunRecord {
  long long task = 0;
  std::size_t condition = 0;
  std::size_t variant = 0;
  int run = 0;
  // The world the run was made in (tasks.world_seed): runs that share it are dependent,
  // so they belong to one unit of analysis (protocol §7.1).
  std::uint64_t world_seed = 0;
  double tpd = 0.0;
  double autd = 0.0;
  bool success = false;
  int robots = 0;
  int steps = 0;
  int box_blocked = 0;
  int box_swept = 0;
  int robot_collisions = 0;
  int wall = 0;
  double evaluations = 0.0;
  double screens = 0.0;
  double cpu_seconds = 0.0;
  // The UTD half-time: the first (linearly interpolated) t with UTD(t) <= UTD(0) / 2,
  // censored at the horizon H when UTD never halves; 0 when UTD(0) = 0.
  double t50 = 0.0;
  // The team's capture time: the step the last goal was captured, censored at H.
  double capture_time = 0.0;
  // The mean over robots of each one's capture step, censored at H when not captured.
  double robot_capture_time = 0.0;
  // The mean over robots of path length / (steps moved x v): 1 when every move is v
  // long. A robot moves until its capture step, or the run's last step if never captured.
  double move_per_v = 0.0;
  // The part of TPD from robots whose path was shorter than the ideal pursuer's:
  // the sum of P_ideal - L over them (TPD sums |L - P_ideal| over every robot).
  double tpd_below_ideal = 0.0;
};

// A task that threw instead of storing a run (table failures), until a rerun stores it.
struct FailedTask {
  long long task = 0;
  std::size_t condition = 0;
  std::size_t variant = 0;
  int run = 0;
  std::string message;
  std::string failed_utc;
};

struct ConditionInfo {
  std::string label;
  int problem = 0;
  int robots = 0;
  int obstacles = 0;
  double speed = 0.0;
  // The label without its world-size axes (problem, robots, obstacles, speed, width,
  // density): the conditions judged together, trends over those axes included.
  std::string group;
  int horizon = 0;
  double screen_cost = 0.0;
};

// The world-size axes a figure or a trend claim varies.
enum class WorldAxis { speed, robots, obstacles };
double axis_value(const ConditionInfo& c, WorldAxis a);
const char* axis_symbol(WorldAxis a);  // "v", "n", "m"
const char* axis_name(WorldAxis a);    // "speed", "robots", "obstacles"

struct RunSet {
  std::string experiment;
  int runs_per_cell = 0;
  std::vector<ConditionInfo> conditions;
  std::vector<std::string> variants;  // labels
  std::vector<RunRecord> runs;        // by task id
  std::vector<FailedTask> failures;   // by task id
  std::size_t tasks = 0;              // in the experiment: stored, failed or not run yet

  // Index of the variant labelled `label`, or variants.size().
  std::size_t variant(const std::string& label) const;
  // The groups of conditions, in order of first appearance.
  std::vector<std::string> groups() const;
  // The same set with only the runs of conditions in `group`.
  RunSet only_group(const std::string& group) const;
  // The values of `axis` among the stored runs' conditions, ascending.
  std::vector<double> levels(WorldAxis axis) const;
};

// `label` ("problem=3 screen_cost=1") without its words that start with any of
// `keys` ("problem="), or `empty` when no word is left.
std::string label_without(const std::string& label, std::initializer_list<std::string_view> keys,
                          const std::string& empty);

// One run's per-step record, t = 0, 1, ..., its last step.
struct StepCurve {
  std::vector<double> utd;          // UTD(t)
  std::vector<double> planning_cpu;  // thread CPU seconds of the plans that led to UTD(t): steps 0..t-1
  double spent = 0.0;                // all of them, the last step's plan included
};
// Every stored run's curve, by task id.
std::map<long long, StepCurve> load_step_curves(sql::Database& db);

// The recorded failures, by task id (none in a database written before they were).
std::vector<FailedTask> load_failures(sql::Database& db);

// The experiment's name, k, conditions and variants, without runs.
RunSet load_layout(sql::Database& db);
// The layout, every stored run and every recorded failure, the runs' t50 from
// `curves` (load_step_curves of the same database). Throws Error for an experiment
// with no stored run ("<experiment>: has no stored runs", with its failures).
RunSet load_runs(sql::Database& db, const std::map<long long, StepCurve>& curves);
// The same, reading the curves itself.
RunSet load_runs(sql::Database& db);

}  // namespace swarmbench
