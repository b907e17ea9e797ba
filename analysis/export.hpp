#pragma once
// Export of a results database for pandas and spreadsheets, from the database alone.
//   runs:  one row per stored run, with the task's keys, the condition's world
//          settings, the variant's algorithm and every parameter (param_<name>,
//          defaults resolved), the seeds, and every metric and provenance column;
//   steps: one row per (run, t) with UTD(t), evaluations and planning time.
// CSV has a header row; JSON is an array of objects with the same names.
#include <ostream>
#include <string>

#include "experiments/sqlite.hpp"

namespace swarmbench {

enum class ExportFormat { csv, json };

// The query behind a table (runs, steps or robots), whose column names are the export's:
// runs has one param_<name> column per parameter name in the database. Throws Error
// naming --table for another table.
std::string export_query(sql::Database& db, const std::string& table);
// Seeds are 16 hex digits, some of which read as numbers ("95134509366734e0" is a float
// to a CSV reader): always text, a quoted string in CSV, a string in JSON.
bool is_seed_column(const std::string& column);

void export_table(sql::Database& db, const std::string& table, ExportFormat format, std::ostream& out);

}  // namespace swarmbench
