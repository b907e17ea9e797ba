#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "experiments/run_columns.hpp"
#include "experiments/store.hpp"

namespace swarmbench::cli {

void add_migrate(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("migrate", "Upgrade results databases of an older schema in place");
  auto dbs = std::make_shared<std::vector<std::string>>();
  sub->add_option("db", *dbs, "Results databases (each in one transaction; nothing stored is lost)")->required();
  sub->callback([dbs] {
    for (const std::string& db : *dbs) {
      const int from = migrate_results(db);
      if (from == results_schema_version) {
        fmt::print("{}: results schema {} already\n", db, from);
        continue;
      }
      std::string added;
      for (const ColumnMigration& m : column_migrations()) {
        if (m.schema > from) added += fmt::format("{}{}.{}", added.empty() ? "" : ", ", m.table, m.column);
      }
      fmt::print("{}: results schema {} -> {} (added {})\n", db, from, results_schema_version, added);
    }
  });
}

}  // namespace swarmbench::cli
