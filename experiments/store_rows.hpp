#pragma once
// The rows of a results database that the spec alone determines: the experiment, its
// conditions, variants (with variant_params) and every task. Creating a database and
// growing one (store_extend.hpp) write them with the same code, so a grown database
// holds what its larger spec would have created.
#include <string>

#include "algorithms/params.hpp"
#include "experiments/spec.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench::store_rows {

std::string utc_now();

// {"name": value, ...}: every parameter, defaults resolved; with the algorithm's name,
// what identifies a variant.
std::string params_json(const ParamValues& params);

// The experiment row (id 1), created at `created_utc`.
void insert_experiment(sql::Database& db, const ExperimentSpec& spec, const std::string& created_utc);

// Every condition and task, one condition at a time in task-id order, so writing them
// holds one condition in memory however large the sweep.
void insert_conditions_and_tasks(sql::Database& db, const ExperimentSpec& spec);

// Every variant and its resolved parameters.
void insert_variants(sql::Database& db, const ExperimentSpec& spec);

}  // namespace swarmbench::store_rows
