#pragma once
// The results database's per-run tables (runs, robots, steps), each declared once, as a
// list of columns: its name, its SQL declaration, what kind of value it holds, and how
// that value comes from a finished run. Everything that names these columns is made
// from the lists: the CREATE TABLE and the INSERT the store runs, the values replay
// compares (reproducible_run_values, and every robot's and step's), and the columns
// `export` writes (analysis/export.hpp). docs/architecture.md says how to add a column.
//
// The lists are the schema (docs/results.md): their order is the tables' column order.
// Renaming, retyping, reordering or adding a column changes what a database holds, so it
// comes with a new results_schema_version (store.hpp). An added column goes last in its
// list and comes with a ColumnMigration, which fills it in older databases; and
// tests/test_run_columns.cpp checks that a database of the previous schema, made by an
// earlier build, migrates to what this build writes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "experiments/sqlite.hpp"
#include "experiments/store.hpp"

namespace swarmbench {

// A value as SQLite stores it: NULL, an integer, a real or text.
using StoredValue = std::variant<std::monostate, std::int64_t, double, std::string>;

// What a column holds, which says who compares it.
enum class ColumnRole {
  key,           // which row it is: task_id, and robot or t
  reproducible,  // a pure function of (spec, task id): replay compares it bit for bit
  measured,      // a time measured on the machine that ran it: never compared
  provenance,    // when, where and by which build the run was stored: never compared
};

// A finished run as the store writes it: its result, and when and where it was stored.
// Replay builds one with both strings empty: it compares no provenance.
struct StoredRun {
  const TaskResult& result;
  std::string finished_utc;
  std::string host;
};

struct RunColumn {
  const char* name;
  const char* declaration;  // what follows the name in CREATE TABLE: "REAL NOT NULL"
  ColumnRole role;
  // The value of row `row` of the run (robot i in robots, step t in steps, 0 in runs),
  // for row < RunTable::rows(run.result): an integer for an INTEGER column, a real for
  // a REAL one, text for TEXT, or NULL where the declaration allows it.
  StoredValue (*value)(const StoredRun& run, std::size_t row);
};

struct RunTable {
  const char* name;
  // The column that tells one run's rows apart ("robot", "t"); nullptr for runs, which
  // has one row per run.
  const char* row_key;
  const char* constraints;  // after the columns in CREATE TABLE ("PRIMARY KEY (...)"), or ""
  std::size_t (*rows)(const TaskResult& result);  // how many rows a run has in it
  std::span<const RunColumn> columns;             // in schema order, task_id first

  // "CREATE TABLE name (column declaration, ..., constraints);": the table in the schema.
  std::string create_sql() const;
  // "INSERT INTO name (every column) VALUES (?, ...)", bound by insert_run_rows.
  std::string insert_sql() const;
  // The columns replay compares, in schema order.
  std::vector<const RunColumn*> reproducible_columns() const;
  // The column called `column`, or nullptr.
  const RunColumn* find(std::string_view column) const;
};

// runs, robots and steps, in schema order.
const std::array<RunTable, 3>& run_tables();
// The table called `name` (runs, robots or steps); throws Error for another name.
const RunTable& run_table(std::string_view name);

// A column added to a run table in schema `schema`, and the SQL expression that fills it,
// row by row, from what a database of the schema before holds (`swarmbench migrate`).
struct ColumnMigration {
  int schema;
  const char* table;
  const char* column;
  const char* fill;  // "(SELECT min(capture_step) FROM robots WHERE ...)"
};
// Every column added since the oldest schema migrate_results upgrades, oldest first.
std::span<const ColumnMigration> column_migrations();

// Inserts every row a run has in each of the run tables (in the caller's transaction).
void insert_run_rows(sql::Database& db, const StoredRun& run);

// A stored value as replay compares it: a number, with NULL as NaN. Text is never
// reproducible, so it has no number: NaN too.
double comparable_value(const StoredValue& value);
// Whether two comparable values are the same: the same bits, or both NaN (NULL).
bool same_bits(double a, double b);

// The reproducible values of a run's row in `runs`, by column, in schema order: what
// replay and the contract's determinism check compare (times and provenance left out).
std::vector<std::pair<std::string, double>> reproducible_run_values(const TaskResult& result);

}  // namespace swarmbench
