// Issue 22, the run-time cases: a progress line that cannot end a run (4), replay of a
// tampered seed (9), messages that give the file or the value as given (11, 12),
// readers that leave no -shm behind (16) and seeds exported as strings (20). Each
// failed on the code before it; none may exit 3 (an internal error).
#include <sys/wait.h>

#include <map>
#include <vector>

#include "cli_experiments_fixture.hpp"

namespace {

class CliRuntime : public CliExperiments {
 protected:
  // A shell command line in the scratch folder; stdout and stderr as the line says.
  int shell(const std::string& line) const {
    const int status = std::system(("cd " + dir_.string() + " && " + line + " </dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
};

// Splits a CSV line, keeping each field as written (quotes included).
std::vector<std::string> raw_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (const char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Case 4: progress lines every 10 ms (SWARMBENCH_PROGRESS_PERIOD) into a full stderr.
TEST_F(CliRuntime, AFullStderrStopsProgressLinesNeverTheRun) {
  const std::string spec = path("spec.toml").string();
  // The period is honoured: lines come while the run goes, then the final one.
  ASSERT_EQ(shell("SWARMBENCH_PROGRESS_PERIOD=0.01 " + std::string(SWARMBENCH_BIN) + " run " + spec +
                  " --db lines.db --threads 1 >/dev/null 2>progress.txt"),
            0);
  const std::vector<std::string> progress = lines_of(slurp(path("progress.txt")));
  ASSERT_GE(progress.size(), 2U) << slurp(path("progress.txt"));
  EXPECT_NE(progress.back().find("20/20 runs"), std::string::npos) << progress.back();
  EXPECT_NE(progress.back().find("took"), std::string::npos) << progress.back();
  // Into /dev/full: every periodic line and the final "took" line fail; the run does not.
  const int code = shell("SWARMBENCH_PROGRESS_PERIOD=0.01 " + std::string(SWARMBENCH_BIN) + " run " + spec +
                         " --db full.db --threads 1 >out.txt 2>/dev/full");
  EXPECT_EQ(code, 0) << slurp(path("out.txt"));
  EXPECT_EQ(stored(path("full.db").string()), tasks);
  EXPECT_NE(slurp(path("out.txt")).find("20 of 20 in all"), std::string::npos) << slurp(path("out.txt"));
  EXPECT_EQ(results(path("full.db").string()), results(path("lines.db").string()));
  // A short run (no periodic line) only has the final one to fail.
  EXPECT_EQ(shell(std::string(SWARMBENCH_BIN) + " run " + spec + " --db short.db >/dev/null 2>/dev/full"), 0);
  EXPECT_EQ(stored(path("short.db").string()), tasks);
}

// Case 9: every stored seed is compared, so an edited one is a difference.
TEST_F(CliRuntime, ReplayComparesEveryStoredSeed) {
  const std::string db = complete_db();
  const Result same = run("replay " + db + " 3");
  ASSERT_EQ(same.code, 0) << same.err;
  for (const char* name : {"tasks.world_seed", "tasks.optimizer_seed", "experiment.master_seed"}) {
    EXPECT_NE(same.out.find(name), std::string::npos) << name << "\n" << same.out;
  }
  EXPECT_EQ(same.out.find("DIFFERS"), std::string::npos) << same.out;
  const std::vector<std::pair<std::string, std::string>> tampered{
      {"UPDATE tasks SET world_seed = '0000000000000001' WHERE task_id = 3", "tasks.world_seed"},
      {"UPDATE tasks SET optimizer_seed = '0000000000000001' WHERE task_id = 3", "tasks.optimizer_seed"},
      {"UPDATE experiment SET master_seed = '12'", "experiment.master_seed"}};
  for (const auto& [sql, name] : tampered) {
    const std::string copy = path("tampered.db").string();
    fs::copy_file(db, copy, fs::copy_options::overwrite_existing);
    execute(copy, sql);
    const Result one = run("replay " + copy + " 3");
    EXPECT_EQ(one.code, 1) << sql;
    EXPECT_TRUE(one_error_line(one.err)) << one.err;
    EXPECT_NE(one.err.find("values differ"), std::string::npos) << one.err;
    bool reported = false;
    for (const std::string& line : lines_of(one.out)) {
      reported = reported || (line.find(name) != std::string::npos && line.find("DIFFERS") != std::string::npos);
    }
    EXPECT_TRUE(reported) << sql << "\n" << one.out;
    const Result all = run("replay " + copy + " --all");
    EXPECT_EQ(all.code, 1) << sql;
    EXPECT_NE(all.out.find("DIFFER"), std::string::npos) << all.out;
    EXPECT_EQ(all.out.find(" 0 of "), std::string::npos);
  }
}

// Case 11: a database without runs is named by its file, not only its experiment.
TEST_F(CliRuntime, ADatabaseWithNoRunsIsNamedByItsFile) {
  const std::string db = complete_db("zero.db");
  execute(db, "DELETE FROM steps; DELETE FROM robots; DELETE FROM runs");
  for (const std::string& args : {"report " + db + " -o " + path("out").string(), "claims " + db}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_TRUE(one_error_line(r.err)) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(db), std::string::npos) << args << " -> " << r.err;
    EXPECT_NE(r.err.find("has no stored runs"), std::string::npos) << args << " -> " << r.err;
  }
  EXPECT_FALSE(fs::exists(path("out")));
}

// Case 12: a task id is shown as given, never clamped or wrapped.
TEST_F(CliRuntime, ReplayShowsATaskIdAsGiven) {
  const std::string db = complete_db();
  for (const std::string id : {"18446744073709551616", "-1", "99999999999999999999999", "20"}) {
    const auto before = snapshot();
    const Result r = run("replay " + db + " " + id);
    EXPECT_NE(r.code, 0) << id;
    EXPECT_NE(r.code, 3) << id;
    EXPECT_TRUE(one_error_line(r.err)) << id << "\n" << r.err;
    EXPECT_NE(r.err.find("task " + id + " "), std::string::npos) << id << " -> " << r.err;
    EXPECT_NE(r.err.find("allowed [0, 19]"), std::string::npos) << id << " -> " << r.err;
    for (const char* wrapped : {"18446744073709551615", "9223372036854775807"}) {
      EXPECT_EQ(r.err.find(wrapped), std::string::npos) << id << " -> " << r.err;
    }
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(snapshot() == before);
  }
  const Result word = run("replay " + db + " three");
  EXPECT_EQ(word.code, 1);
  EXPECT_NE(word.err.find("'three'"), std::string::npos) << word.err;
  EXPECT_EQ(run("replay " + db + " 19").code, 0);
}

// Case 16: readers of a database whose -wal holds runs (a copy of a killed run's files,
// or one whose -shm went) see those runs and leave no -shm behind.
TEST_F(CliRuntime, ReadersOfAnUnmergedLogLeaveNoShmBehind) {
  const std::string full = complete_db("full.db");
  fs::create_directory(path("copy"));
  const std::string db = path("copy/r.db").string();
  const std::string partial = path("partial.db").string();
  fs::copy_file(full, partial);
  execute(partial, "DELETE FROM steps WHERE task_id = 19; DELETE FROM robots WHERE task_id = 19; "
                   "DELETE FROM runs WHERE task_id = 19");
  {
    // Task 19's run goes into the log only: no checkpoint while the files are copied.
    Database d(partial, Database::Mode::read_write_create);
    d.exec("PRAGMA journal_mode = WAL");
    d.exec("PRAGMA wal_autocheckpoint = 0");
    d.exec("ATTACH '" + full + "' AS f; INSERT INTO runs SELECT * FROM f.runs WHERE task_id = 19; "
           "INSERT INTO robots SELECT * FROM f.robots WHERE task_id = 19; "
           "INSERT INTO steps SELECT * FROM f.steps WHERE task_id = 19; DETACH f");
    fs::copy_file(partial, db);
    fs::copy_file(partial + "-wal", db + "-wal");
  }
  ASSERT_GT(fs::file_size(db + "-wal"), 0U);
  ASSERT_FALSE(fs::exists(db + "-shm"));
  const std::string wal = slurp(db + "-wal");
  const std::string main_file = slurp(db);
  const std::vector<std::string> readers{"table " + db, "export " + db, "claims " + db, "replay " + db + " 19",
                                         "report " + db + " -o " + path("out").string(), "tune " + db};
  for (const std::string& args : readers) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(db + "-shm")) << args << " left " << db << "-shm";
    EXPECT_EQ(slurp(db + "-wal"), wal) << args << " changed the log";
    EXPECT_EQ(slurp(db), main_file) << args << " changed the database";
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(path("copy"))) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"r.db", "r.db-wal"})) << args;
  }
  // The run in the log is read: 20 rows and a header, task 19 among them.
  const Result csv = run("export " + db);
  ASSERT_EQ(csv.code, 0);
  EXPECT_EQ(lines_of(csv.out).size(), 21U);
  // While a writer holds the database its -shm is the writer's, and stays.
  Database writer(db, Database::Mode::read_write_create);
  writer.exec("PRAGMA journal_mode = WAL");
  { Statement q(writer, "SELECT count(*) FROM runs"); ASSERT_TRUE(q.step()); EXPECT_EQ(q.integer(0), tasks); }
  ASSERT_TRUE(fs::exists(db + "-shm"));
  EXPECT_EQ(run("table " + db).code, 0);
  EXPECT_TRUE(fs::exists(db + "-shm"));
}

// Case 20: seeds are strings, quoted in CSV, whatever their digits look like.
TEST_F(CliRuntime, SeedsAreExportedAsStrings) {
  const std::string db = complete_db();
  // A seed of digits and one 'e' reads as a float unless it is quoted.
  execute(db, "UPDATE tasks SET world_seed = '95134509366734e0' WHERE task_id = 2");
  const Result csv = run("export " + db);
  ASSERT_EQ(csv.code, 0) << csv.err;
  const std::vector<std::string> rows = lines_of(csv.out);
  ASSERT_EQ(rows.size(), 21U);
  const std::vector<std::string> header = raw_fields(rows[0]);
  std::vector<std::size_t> seeds;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "world_seed" || header[c] == "optimizer_seed") seeds.push_back(c);
  }
  ASSERT_EQ(seeds.size(), 2U) << rows[0];
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string> fields = raw_fields(rows[r]);
    ASSERT_EQ(fields.size(), header.size()) << rows[r];
    for (const std::size_t c : seeds) {
      EXPECT_EQ(fields[c].size(), 18U) << rows[r];
      EXPECT_EQ(fields[c].front(), '"') << rows[r];
      EXPECT_EQ(fields[c].back(), '"') << rows[r];
    }
  }
  EXPECT_NE(csv.out.find(",\"95134509366734e0\","), std::string::npos);
  const Result json = run("export " + db + " --format json");
  ASSERT_EQ(json.code, 0) << json.err;
  EXPECT_NE(json.out.find("\"world_seed\": \"95134509366734e0\""), std::string::npos);
  std::size_t quoted = 0;
  for (std::size_t at = json.out.find("_seed\": \""); at != std::string::npos; at = json.out.find("_seed\": \"", at + 1)) {
    ++quoted;
  }
  EXPECT_EQ(quoted, 2U * tasks);
}

}  // namespace
