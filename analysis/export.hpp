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

void export_table(sql::Database& db, const std::string& table, ExportFormat format, std::ostream& out);

}  // namespace swarmbench
