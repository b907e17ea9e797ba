// The run tables (runs, robots, steps) as run_columns.hpp declares them: a new database
// has exactly those columns and every value has its column's type; and a database of
// the current schema made by the build before the declarations existed
// (tests/fixtures/schema5/, see its README.md) has the same tables and columns as a new
// one, exports byte for byte as that build exported it, loads the values it holds,
// replays bit for bit, and takes new runs equal to the ones that build stored; and
// text, escapes and UTF-8 among it, exports as stored.
#include "experiments/run_columns.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "database_rows.hpp"
#include "scratch_dir.hpp"

#include "analysis/export.hpp"
#include "analysis/run_records.hpp"
#include "core/error.hpp"
#include "experiments/replay.hpp"
#include "experiments/runner.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

const fs::path fixture_dir = fs::path(SWARMBENCH_SOURCE_DIR) / "tests" / "fixtures" / "schema5";

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every table's columns, foreign keys and indexes as SQLite reports them (PRAGMA
// table_info, foreign_key_list, index_list), table by table: what a reader can rely on,
// whatever the layout of the CREATE TABLE text.
std::string table_layout(sql::Database& db) {
  std::vector<std::string> tables;
  for (sql::Statement q(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name"); q.step();) {
    tables.push_back(q.text(0));
  }
  std::string out;
  for (const std::string& t : tables) {
    out += t + ":\n";
    for (const char* pragma : {"table_info", "foreign_key_list", "index_list"}) {
      for (sql::Statement q(db, fmt::format("SELECT * FROM pragma_{}('{}')", pragma, t)); q.step();) {
        out += fmt::format("  {}:", pragma);
        for (int c = 0; c < q.columns(); ++c) {
          out += fmt::format(" {}={}", q.column_name(c), testing_rows::value_text(q, c));
        }
        out += "\n";
      }
    }
  }
  return out;
}

// "table.column" for every column that replay does not compare: times and provenance.
std::set<std::string> uncompared_columns() {
  std::set<std::string> out;
  for (const RunTable& t : run_tables()) {
    for (const RunColumn& c : t.columns) {
      const bool compared = c.role == ColumnRole::key || c.role == ColumnRole::reproducible;
      if (!compared) out.insert(std::string(t.name) + "." + c.name);
    }
  }
  return out;
}

// A CSV as export writes it: a header, then rows of fields, quoted when they must be.
std::vector<std::map<std::string, std::string>> exported_csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> lines(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted && ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
      field += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (!quoted && (ch == ',' || ch == '\n')) {
      lines.back().push_back(field);
      field.clear();
      if (ch == '\n') lines.emplace_back();
    } else {
      field += ch;
    }
  }
  std::vector<std::map<std::string, std::string>> rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].empty()) continue;
    std::map<std::string, std::string>& row = rows.emplace_back();
    for (std::size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c) row[lines[0][c]] = lines[r][c];
  }
  return rows;
}

// An export without the columns added since schema 5, each the last of its table (a
// number or NULL): what the build that made the fixture exported.
std::string without_migrated_columns(std::string text, std::string_view table, ExportFormat format) {
  for (const ColumnMigration& m : column_migrations()) {
    if (m.table != table) continue;
    const std::string value = format == ExportFormat::csv ? "[-0-9.e+]*" : "(null|[-0-9.e+]+)";
    const std::regex column(format == ExportFormat::csv ? fmt::format(",({}|{})\n", m.column, value)
                                                        : fmt::format(", \"{}\": {}\\}}", m.column, value));
    text = std::regex_replace(text, column, format == ExportFormat::csv ? "\n" : "}");
  }
  return text;
}

const char* small_spec = R"(name = "columns"
runs = 1
master_seed = 3
[world]
robots = 3
obstacles = 4
horizon = 15
[[algorithms]]
name = "greedy"
)";

class RunColumnsTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_scratch_dir("swarmbench-run-columns-"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // A copy of the fixture database, which no test may change, migrated to this build's
  // schema (`swarmbench migrate`).
  std::string fixture_copy() const {
    fs::copy_file(fixture_dir / "results.db", dir_ / "fixture.db");
    EXPECT_EQ(migrate_results(path("fixture.db")), 5);
    return path("fixture.db");
  }
  static ExperimentSpec stored_spec_of(const std::string& db_path) {
    sql::Database db = open_results(db_path);
    return stored_spec(db);  // made before numerics 2: read at numerics 1
  }
  fs::path dir_;
};

TEST_F(RunColumnsTest, ANewDatabaseHasTheDeclaredColumnsInOrder) {
  const ExperimentSpec spec = parse_spec(small_spec, "columns.toml");
  { Store store(path("new.db"), spec); }
  sql::Database db = open_results(path("new.db"));
  for (const RunTable& t : run_tables()) {
    std::vector<std::string> declared;
    for (const RunColumn& c : t.columns) declared.push_back(fmt::format("{} {}", c.name, c.declaration));
    std::vector<std::string> stored;  // "name TYPE", with " NOT NULL" when SQLite says so
    for (sql::Statement q(db, fmt::format("SELECT name, type, \"notnull\" FROM pragma_table_info('{}')", t.name));
         q.step();) {
      stored.push_back(q.text(0) + " " + q.text(1) + (q.integer(2) != 0 ? " NOT NULL" : ""));
    }
    ASSERT_EQ(stored.size(), declared.size()) << t.name;
    for (std::size_t c = 0; c < stored.size(); ++c) {
      const std::string& d = declared[c];
      const bool not_null = d.find("NOT NULL") != std::string::npos;
      EXPECT_EQ(d.substr(0, d.find(' ', d.find(' ') + 1)) + (not_null ? " NOT NULL" : ""), stored[c]) << t.name;
    }
  }
}

TEST_F(RunColumnsTest, EveryValueHasItsColumnsType) {
  const ExperimentSpec spec = parse_spec(small_spec, "columns.toml");
  const TaskResult result = run_task(spec, 0, false);
  const StoredRun run{result, "2026-12-21T00:00:00Z", "here"};
  std::size_t nulls = 0;
  for (const RunTable& t : run_tables()) {
    ASSERT_GT(t.rows(result), 0u) << t.name;
    for (std::size_t row = 0; row < t.rows(result); ++row) {
      for (const RunColumn& c : t.columns) {
        const StoredValue v = c.value(run, row);
        const std::string declaration = c.declaration;
        const std::string at = fmt::format("{}[{}].{}", t.name, row, c.name);
        if (std::holds_alternative<std::monostate>(v)) {
          ++nulls;
          EXPECT_EQ(declaration.find("NOT NULL"), std::string::npos) << at;
          EXPECT_EQ(declaration.find("PRIMARY KEY"), std::string::npos) << at;
        } else if (declaration.rfind("INTEGER", 0) == 0) {
          EXPECT_TRUE(std::holds_alternative<std::int64_t>(v)) << at;
        } else if (declaration.rfind("REAL", 0) == 0) {
          EXPECT_TRUE(std::holds_alternative<double>(v)) << at;
        } else {
          EXPECT_EQ(declaration.rfind("TEXT", 0), 0u) << at;
          EXPECT_TRUE(std::holds_alternative<std::string>(v)) << at;
        }
      }
    }
  }
  EXPECT_GE(nulls, 4u);  // the last step's costs, at least
  EXPECT_EQ(std::get<std::string>(run_table("runs").find("host")->value(run, 0)), "here");
}

TEST_F(RunColumnsTest, ReplayComparesTheReproducibleColumnsOfRuns) {
  std::vector<std::string> names;
  for (const auto& [name, value] : reproducible_run_values(TaskResult{})) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"tpd", "autd", "success", "captured", "robots", "steps",
                                             "collisions_obstacle", "collisions_robot", "collisions_box_blocked",
                                             "collisions_box_swept", "collisions_wall", "min_clearance_obstacle",
                                             "min_clearance_robot", "path_length", "ideal_path_length", "evaluations",
                                             "screen_calls", "first_capture_step"}));
  EXPECT_THROW(run_table("trajectories"), Error);
}

TEST_F(RunColumnsTest, TheFixtureHasTheSchemaOfANewDatabase) {
  const std::string old_db = fixture_copy();
  { Store store(path("new.db"), stored_spec_of(old_db)); }
  sql::Database made_before = open_results(old_db);
  sql::Database made_now = open_results(path("new.db"));
  EXPECT_EQ(table_layout(made_before), table_layout(made_now));
  for (sql::Database* db : {&made_before, &made_now}) {
    sql::Statement q(*db, "SELECT value FROM meta WHERE key = 'schema_version'");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.text(0), std::to_string(results_schema_version));
  }
}

// So that a column written, read or compared in another's place shows in the tests below.
TEST_F(RunColumnsTest, TheFixtureHoldsMoreThanOneValueInEveryReproducibleColumn) {
  sql::Database db = open_results(fixture_copy());
  for (const RunTable& t : run_tables()) {
    for (const RunColumn* c : t.reproducible_columns()) {
      sql::Statement q(db, fmt::format("SELECT count(DISTINCT coalesce({}, 'NULL')) FROM {}", c->name, t.name));
      ASSERT_TRUE(q.step());
      EXPECT_GE(q.integer(0), 2) << t.name << "." << c->name;
    }
  }
}

TEST_F(RunColumnsTest, TheFixtureExportsByteForByteAsTheBuildThatMadeIt) {
  sql::Database db = open_results(fixture_copy());
  for (const char* table : {"runs", "robots", "steps"}) {
    for (const auto format : {ExportFormat::csv, ExportFormat::json}) {
      const std::string name = fmt::format("{}.{}", table, format == ExportFormat::csv ? "csv" : "json");
      std::ostringstream out;
      export_table(db, table, format, out);
      const std::string expected = file_text(fixture_dir / name);
      ASSERT_FALSE(expected.empty()) << name;
      EXPECT_EQ(testing_rows::first_difference(without_migrated_columns(out.str(), table, format), expected), "")
          << name;
    }
  }
}

// Text exports as stored: in JSON with '"', '\\' and every control character escaped and
// every other byte (UTF-8 beyond ASCII too) as it is, so a JSON reader gets the stored
// text back; in CSV quoted, quotes doubled.
TEST_F(RunColumnsTest, ExportedTextReadsBackAsStored) {
  const std::string db = fixture_copy();
  const std::string host = "a\"b\\c\nd\te\x01\x1f\r caf\xc3\xa9 \xe2\x88\x9a" "2";  // café √2
  {
    sql::Database w(db, sql::Database::Mode::read_write_create);
    sql::Statement(w, "UPDATE runs SET host = ?1 WHERE task_id = (SELECT min(task_id) FROM runs)").bind(1, host).run();
  }
  sql::Database r = open_results(db);
  std::ostringstream json;
  export_table(r, "runs", ExportFormat::json, json);
  const std::string escaped = "\"host\": \"a\\\"b\\\\c\\nd\\te\\u0001\\u001f\\u000d caf\xc3\xa9 \xe2\x88\x9a" "2\",";
  EXPECT_NE(json.str().find(escaped), std::string::npos) << json.str().substr(0, 2000);
  std::ostringstream csv;
  export_table(r, "runs", ExportFormat::csv, csv);
  EXPECT_NE(csv.str().find(",\"a\"\"b\\c\nd\te\x01\x1f\r caf\xc3\xa9 \xe2\x88\x9a" "2\","), std::string::npos);
  // A bare carriage return is a line break to CSV readers (RFC 4180): quoted as well.
  {
    sql::Database w(db, sql::Database::Mode::read_write_create);
    sql::Statement(w, "UPDATE runs SET host = 'a\rb' WHERE task_id = (SELECT min(task_id) FROM runs)").run();
  }
  std::ostringstream cr;
  export_table(r, "runs", ExportFormat::csv, cr);
  EXPECT_NE(cr.str().find(",\"a\rb\","), std::string::npos);
}

// Migrating keeps every stored value and fills each added column from what the database
// holds; the fixture replays bit for bit afterwards (below), the added columns compared too.
TEST_F(RunColumnsTest, MigratingTheFixtureKeepsEveryValueAndFillsTheAddedColumns) {
  const std::string db = fixture_copy();
  sql::Database d = open_results(db);
  for (sql::Statement q(d, "SELECT count(*), sum(first_capture_step IS NULL), sum(first_capture_step IS NOT (SELECT "
                           "min(capture_step) FROM robots r WHERE r.task_id = runs.task_id)) FROM runs");
       q.step();) {
    EXPECT_EQ(q.integer(0), 8);
    EXPECT_EQ(q.integer(1), 2);  // the two runs that captured no robot
    EXPECT_EQ(q.integer(2), 0);
  }
  std::set<std::string> added = uncompared_columns();
  for (const ColumnMigration& m : column_migrations()) added.insert(std::string(m.table) + "." + m.column);
  fs::copy_file(fixture_dir / "results.db", path("raw.db"));
  {
    sql::Database raw(path("raw.db"), sql::Database::Mode::read_write_create);
    raw.exec(fmt::format("UPDATE meta SET value = '{}' WHERE key = 'schema_version'", results_schema_version));
  }
  std::string before = testing_rows::database_rows(path("raw.db"), added);
  std::string after = testing_rows::database_rows(db, added);
  // The schema's text and version are what changed, and the (empty) writer tables added.
  const auto data = [](const std::string& rows) { return rows.substr(rows.find("\n== ")); };
  const std::string empty_added = "\n== convergence: 0 rows";
  ASSERT_NE(after.find(empty_added), std::string::npos);
  after.erase(after.find(empty_added), empty_added.size());
  EXPECT_EQ(testing_rows::first_difference(data(after), data(before)), "");
  EXPECT_EQ(migrate_results(db), results_schema_version);  // a second time: nothing to do
}

// trajectories and collisions export every stored row, in key order, each value as the
// other tables' are (shortest round-trip numbers, NULL empty); a database without them
// is refused with the way to store them.
TEST_F(RunColumnsTest, TrajectoriesAndCollisionsExportEveryStoredRow) {
  sql::Database db = open_results(fixture_copy());
  for (const char* table : {"trajectories", "collisions"}) {
    std::ostringstream out;
    export_table(db, table, ExportFormat::csv, out);
    const auto rows = exported_csv_rows(out.str());
    const std::string key = std::string(table) == "trajectories" ? "t, kind, id" : "step, robot, kind, other";
    sql::Statement q(db, fmt::format("SELECT * FROM {} ORDER BY task_id, {}", table, key));
    std::size_t n = 0;
    for (; q.step(); ++n) {
      ASSERT_LT(n, rows.size()) << table;
      for (int c = 0; c < q.columns(); ++c) {
        const std::string stored = q.is_null(c) ? "" : q.kind(c) == sql::Statement::Kind::real ? fmt::format("{}", q.real(c))
                                                                                              : q.text(c);
        EXPECT_EQ(rows[n].at(q.column_name(c)), stored) << table << " row " << n << " " << q.column_name(c);
      }
    }
    EXPECT_EQ(rows.size(), n) << table;
    EXPECT_GT(n, 10u) << table;
    std::ostringstream json;
    export_table(db, table, ExportFormat::json, json);
    const std::string text = json.str();
    EXPECT_EQ(std::count(text.begin(), text.end(), '{'), static_cast<std::ptrdiff_t>(n)) << table;
  }
  const ExperimentSpec spec = parse_spec(small_spec, "columns.toml");
  { Store store(path("plain.db"), spec); }
  sql::Database plain = open_results(path("plain.db"));
  std::ostringstream out;
  try {
    export_table(plain, "trajectories", ExportFormat::csv, out);
    ADD_FAILURE() << "a database without trajectories exported them";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--table trajectories: " + path("plain.db") + " stores no trajectories"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(out.str(), "");
}

TEST_F(RunColumnsTest, TheFixtureLoadsTheValuesItsExportHolds) {
  sql::Database db = open_results(fixture_copy());
  const RunSet set = load_runs(db);
  const auto rows = exported_csv_rows(file_text(fixture_dir / "runs.csv"));
  ASSERT_EQ(set.runs.size(), rows.size());
  ASSERT_GT(rows.size(), 0u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RunRecord& r = set.runs[i];
    const auto& row = rows[i];
    const auto number = [&](const char* column) { return std::stod(row.at(column)); };
    EXPECT_EQ(r.task, std::stoll(row.at("task_id")));
    EXPECT_EQ(r.condition, std::stoul(row.at("condition")));
    EXPECT_EQ(r.variant, std::stoul(row.at("variant")));
    EXPECT_EQ(r.run, std::stoi(row.at("run")));
    EXPECT_EQ(r.world_seed, std::stoull(row.at("world_seed"), nullptr, 16));
    EXPECT_EQ(r.tpd, number("tpd"));
    EXPECT_EQ(r.autd, number("autd"));
    EXPECT_EQ(r.success, row.at("success") == "1");
    EXPECT_EQ(r.robots, std::stoi(row.at("robots")));
    EXPECT_EQ(r.steps, std::stoi(row.at("steps")));
    EXPECT_EQ(r.box_blocked, std::stoi(row.at("collisions_box_blocked")));
    EXPECT_EQ(r.box_swept, std::stoi(row.at("collisions_box_swept")));
    EXPECT_EQ(r.robot_collisions, std::stoi(row.at("collisions_robot")));
    EXPECT_EQ(r.wall, std::stoi(row.at("collisions_wall")));
    EXPECT_EQ(r.evaluations, number("evaluations"));
    EXPECT_EQ(r.screens, number("screen_calls"));
    EXPECT_EQ(r.cpu_seconds, number("planning_cpu_seconds"));
  }
}

TEST_F(RunColumnsTest, TheFixtureReplaysBitForBit) {
  sql::Database db = open_results(fixture_copy());
  std::vector<std::size_t> ids;
  for (sql::Statement q(db, "SELECT task_id FROM runs ORDER BY task_id"); q.step();) {
    ids.push_back(static_cast<std::size_t>(q.integer(0)));
  }
  ASSERT_GT(ids.size(), 0u);
  for (const std::size_t id : ids) {
    const ReplayReport rep = replay_task(db, id);
    EXPECT_TRUE(rep.trajectories) << id;
    EXPECT_GT(rep.values.size(), 100u) << id;
    for (const ReplayedValue& v : rep.values) {
      EXPECT_TRUE(v.equal) << "task " << id << ": " << v.name << " stored " << v.stored << ", replayed " << v.replayed;
    }
  }
}

// Runs stored into the fixture by this build are the runs the build that made it stored:
// every row of every table equal, times and provenance aside.
TEST_F(RunColumnsTest, TheFixtureTakesNewRunsEqualToItsOwn) {
  const std::string db = fixture_copy();
  const std::string before = testing_rows::database_rows(db, uncompared_columns());
  {
    sql::Database w(db, sql::Database::Mode::read_write_create);
    for (const char* table : {"runs", "robots", "steps", "trajectories", "collisions"}) {
      w.exec(fmt::format("DELETE FROM {} WHERE task_id IN (1, 6)", table));
    }
  }
  {
    const ExperimentSpec spec = stored_spec_of(db);
    Store store(db, spec);
    RunOptions options;
    options.threads = 2;
    options.progress = false;
    options.trajectories = true;
    const std::atomic<bool> never{false};
    EXPECT_EQ(run_experiment(spec, store, options, never).completed, 2u);
  }
  EXPECT_EQ(testing_rows::first_difference(testing_rows::database_rows(db, uncompared_columns()), before), "");
}

}  // namespace
}  // namespace swarmbench
