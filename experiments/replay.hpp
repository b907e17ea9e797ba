#pragma once
// Replaying a stored run: the task is run again from the database's own spec and every
// reproducible value it stored (its seeds; the reproducible columns of runs, and of each
// of its robots and steps, as run_columns.hpp declares them; and when it was stored with
// them every trajectory value and collision) is compared
// with the new one bit for bit; a missing or extra row is a difference. Any task of any
// spec can be replayed, explicit worlds included, because a task is a pure function of
// (spec, task id). Wall and CPU times are not compared: they are measurements.
#include <cstddef>
#include <string>
#include <vector>

#include "experiments/sqlite.hpp"
#include "experiments/store.hpp"

namespace swarmbench {

struct ReplayedValue {
  // "runs.tpd", "robots[3].path_length", "steps[17].utd", "trajectories[t=17].robot[3].x",
  // "collisions[step=5].robot[1].box_blocked[2].blocked" (the row's blocked flag), ".count"s,
// "tasks.world_seed", "tasks.optimizer_seed", "experiment.master_seed"
  std::string name;
  double stored = 0.0;
  double replayed = 0.0;
  bool equal = false;  // bitwise (both NULL counts as equal; NULL is stored as NaN here)
  // Seeds are compared as their stored text (a double cannot hold 64 bits): then these
  // are set, `text` is true and the doubles are NaN.
  bool text = false;
  std::string stored_text;
  std::string replayed_text;
};

struct ReplayReport {
  std::size_t task_id = 0;
  std::string label;  // condition, variant and run
  TaskResult result;  // the replayed run, with its recording
  std::vector<ReplayedValue> values;
  bool trajectories = false;  // its stored trajectories and collisions were compared too
  bool convergence = false;   // its stored anytime traces were compared too
  std::size_t differing() const;
};

// Throws Error when the task is out of range or has no stored run, or when this build
// expands the stored spec to another canonical form (another hash: code or defaults
// changed since the run, so its values are not this build's to reproduce).
ReplayReport replay_task(sql::Database& db, std::size_t task_id);

// The database's spec as this build reads it: its stored text, at numerics 1 when it
// names none and was stored before numerics 2 became the default (docs/protocol.md
// §8.1). Throws Error when this build expands it to another hash, or when its
// algorithms are not registered here (require_algorithms).
ExperimentSpec stored_spec(sql::Database& db);

// Throws Error("<command>: DB needs plugin 'p' 1.0 (sha256 ...) for algorithm 'a'; load
// it with --plugin PATH") when an algorithm of the database is not registered here;
// notes on stderr a plugin loaded here that is another build than the one recorded.
void require_algorithms(sql::Database& db, const std::string& command);

}  // namespace swarmbench
