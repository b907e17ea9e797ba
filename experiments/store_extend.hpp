#pragma once
// Growing a stored experiment: a spec that only adds conditions, variants or runs to
// the experiment in a results database extends it (docs/experiments.md, "Growing an
// experiment"). A task's values depend on its condition, its variant and its run, never
// on its id, so every stored run is a run of the larger spec; only the ids move.
#include <cstddef>
#include <string>
#include <vector>

#include "experiments/spec.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

// Where the stored experiment sits in the larger spec; planning writes nothing.
struct ExtensionPlan {
  std::string refusal;                 // empty when the spec extends the experiment; else why not
  std::vector<std::size_t> condition;  // stored condition -> its index in the spec
  std::vector<std::size_t> variant;    // stored variant -> its index in the spec
  std::size_t stored_tasks = 0;
};

// Extends when: the same master seed and world and planner defaults, every stored
// condition (by its canonical text) and variant (algorithm and resolved parameters) is
// one of the spec's, and no fewer runs. Equal conditions or variants pair in order.
ExtensionPlan plan_extension(sql::Database& db, const ExperimentSpec& spec);

// In one transaction: renumbers every stored task id to its id in `spec`, in every table
// with a task_id column (runs, robots, steps, trajectories, collisions, failures, ...),
// and rewrites the experiment row (keeping created_utc), the conditions, variants and
// tasks as `spec` creates them.
void extend(sql::Database& db, const ExperimentSpec& spec, const ExtensionPlan& plan);

}  // namespace swarmbench
