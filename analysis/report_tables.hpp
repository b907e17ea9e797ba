#pragma once
// The report's descriptive tables of one experiment: the summary per condition and
// algorithm, the failed tasks, and every run's provenance (analysis/verdict_tables.hpp
// has the tests' tables).
#include "analysis/run_records.hpp"
#include "analysis/text_table.hpp"
#include "experiments/sqlite.hpp"

namespace swarmbench {

// Per condition and algorithm: means with 95% bootstrap intervals (fixed seeds, so the
// same database gives the same table), time beside distance (last and mean robot capture,
// move length over v), success, collisions by kind and costs per step; for Table 1, the
// paper's values beside.
TextTable summary_table(const RunSet& s);
// Every task that failed (table failures).
TextTable failures_table(const RunSet& s);
// Every run's seeds, parameters, version, commit, compiler, host, finish time, plugin.
TextTable provenance_table(const RunSet& s, sql::Database& db);

}  // namespace swarmbench
