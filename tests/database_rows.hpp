#pragma once
// A results database as text, table by table and row by row (rows sorted), to compare
// two databases value for value.
#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "experiments/sqlite.hpp"
#include "experiments/store.hpp"

namespace swarmbench::testing_rows {

// Columns that measure one machine or moment (times, host), not results.
inline const std::set<std::string> measured_columns{
    "experiment.created_utc", "experiment.host",     "runs.planning_cpu_seconds", "runs.planning_seconds",
    "runs.wall_seconds",      "runs.finished_utc",   "runs.host",                 "steps.planning_cpu_seconds",
    "steps.planning_seconds", "failures.failed_utc", "failures.host"};

inline std::string value_text(const sql::Statement& q, int c) {
  switch (q.kind(c)) {
    case sql::Statement::Kind::integer: return std::to_string(q.integer(c));
    case sql::Statement::Kind::real: return fmt::format("{}", q.real(c));  // round-trips the double
    case sql::Statement::Kind::null: return "NULL";
    default: return fmt::format("'{}'", q.text(c));
  }
}

// Every row of `table` but the columns ("table.column") in `skip`, sorted.
inline std::vector<std::string> rows_of(sql::Database& db, const std::string& table, const std::set<std::string>& skip) {
  std::vector<std::string> rows;
  for (sql::Statement q(db, "SELECT * FROM " + table); q.step();) {
    std::string row;
    for (int c = 0; c < q.columns(); ++c) {
      if (skip.count(table + "." + q.column_name(c)) == 0) row += q.column_name(c) + "=" + value_text(q, c) + " ";
    }
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

// The schema (where its pages lie aside) and every row of every table.
inline std::string database_rows(const std::string& path, const std::set<std::string>& skip = {}) {
  sql::Database db = open_results(path);
  std::string out;
  std::vector<std::string> tables;
  for (sql::Statement q(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"); q.step();) {
    tables.push_back(q.text(0));
  }
  for (const std::string& row : rows_of(db, "sqlite_master", {"sqlite_master.rootpage"})) out += row + "\n";
  for (const std::string& t : tables) {
    const std::vector<std::string> rows = rows_of(db, t, skip);
    out += fmt::format("== {}: {} rows\n", t, rows.size());
    for (const std::string& row : rows) out += row + "\n";
  }
  return out;
}

// "" when `a` and `b` are equal, else their first differing lines: a short message
// where GoogleTest would diff two large texts line by line.
inline std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::size_t at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
  const std::size_t line = a.rfind('\n', at) == std::string::npos ? 0 : a.rfind('\n', at) + 1;
  const auto line_of = [&](const std::string& s) { return s.substr(line, s.find('\n', line) - line); };
  return fmt::format("first difference:\n  {}\n  {}", line_of(a), line_of(b));
}

}  // namespace swarmbench::testing_rows
