#include "experiments/store.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scratch_dir.hpp"

#include "core/error.hpp"
#include "experiments/runner.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

const char* tiny_spec = R"(name = "tiny"
runs = 3
master_seed = 4
[world]
robots = 3
obstacles = [2, 4]
horizon = 25
[[algorithms]]
name = "random"
[[algorithms]]
name = "pso"
)";

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-store-");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  static std::string bytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

// Deterministic columns of every run, as text.
std::string deterministic(const std::string& db_path) {
  sql::Database db = open_results(db_path);
  sql::Statement q(db,
                   "SELECT task_id, tpd, autd, success, captured, steps, collisions_obstacle, collisions_robot, "
                   "min_clearance_obstacle, min_clearance_robot, path_length, ideal_path_length, evaluations "
                   "FROM runs ORDER BY task_id");
  std::string out;
  while (q.step()) {
    for (int c = 0; c < q.columns(); ++c) out += fmt::format("{} ", q.real(c));
    out += "\n";
  }
  sql::Statement s(db, "SELECT task_id, t, utd, evaluations FROM steps ORDER BY task_id, t");
  while (s.step()) out += fmt::format("{} {} {} {}\n", s.integer(0), s.integer(1), s.real(2), s.integer(3));
  return out;
}

TEST_F(StoreTest, CreatesEveryTaskAndStoresRuns) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  Store store(path("r.db"), spec);
  EXPECT_EQ(store.finished(), std::vector<bool>(12, false));
  store.save(run_task(spec, 5, false));
  std::vector<bool> expect(12, false);
  expect[5] = true;
  EXPECT_EQ(store.finished(), expect);
  EXPECT_THROW(store.save(run_task(spec, 5, false)), Error);  // never twice
}

TEST_F(StoreTest, AFailureIsRecordedUntilARerunStoresTheTask) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  const auto failures = [&] {
    sql::Database db = open_results(path("r.db"));
    sql::Statement q(db, "SELECT task_id, message FROM failures ORDER BY task_id");
    std::string out;
    while (q.step()) out += fmt::format("{}: {}\n", q.integer(0), q.text(1));
    return out;
  };
  {
    Store store(path("r.db"), spec);
    store.save_failure(2, "first");
    store.save_failure(2, "second");  // the newest reason replaces the older
    store.save_failure(7, "other");
  }
  EXPECT_EQ(failures(), "2: second\n7: other\n");
  {
    Store store(path("r.db"), spec);
    EXPECT_FALSE(store.finished()[2]);  // a failed task is retried
    store.save(run_task(spec, 2, false));
  }
  EXPECT_EQ(failures(), "7: other\n");
}

TEST_F(StoreTest, TrajectoriesAreStoredOnRequest) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  {
    Store store(path("r.db"), spec);
    store.save(run_task(spec, 0, true));
    store.save(run_task(spec, 1, false));
  }
  const TaskResult again = run_task(spec, 0, true);
  const std::size_t per_frame = 3 + 3 + 2;  // robots, goals, boxes of condition 0
  sql::Database db = open_results(path("r.db"));
  sql::Statement q(db, "SELECT task_id, count(*) FROM trajectories GROUP BY task_id");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.integer(0), 0);
  EXPECT_EQ(static_cast<std::size_t>(q.integer(1)), again.recording->frames.size() * per_frame);
  EXPECT_FALSE(q.step());  // task 1 stored none
}

TEST_F(StoreTest, ThreadCountDoesNotChangeAnyResult) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  const std::atomic<bool> never{false};
  RunOptions one;
  one.threads = 1;
  one.progress = false;
  RunOptions two = one;
  two.threads = 2;
  {
    Store a(path("one.db"), spec);
    EXPECT_EQ(run_experiment(spec, a, one, never).completed, 12U);
    Store b(path("two.db"), spec);
    EXPECT_EQ(run_experiment(spec, b, two, never).completed, 12U);
  }
  const std::string a = deterministic(path("one.db"));
  EXPECT_GT(a.size(), 500U);
  EXPECT_EQ(a, deterministic(path("two.db")));
}

TEST_F(StoreTest, ResumeRunsOnlyWhatIsMissing) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  const std::atomic<bool> never{false};
  RunOptions options;
  options.progress = false;
  {
    Store s(path("r.db"), spec);
    s.save(run_task(spec, 0, false));
    s.save(run_task(spec, 7, false));
    const RunSummary r = run_experiment(spec, s, options, never);
    EXPECT_EQ(r.stored_before, 2U);
    EXPECT_EQ(r.completed, 10U);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(run_experiment(spec, s, options, never).completed, 0U);  // nothing left
  }
  Store fresh(path("full.db"), spec);
  run_experiment(spec, fresh, options, never);
  EXPECT_EQ(deterministic(path("r.db")), deterministic(path("full.db")));
}

TEST_F(StoreTest, AStopRequestStoresWhatFinished) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  const std::atomic<bool> stop{true};
  RunOptions options;
  options.progress = false;
  Store s(path("r.db"), spec);
  const RunSummary r = run_experiment(spec, s, options, stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.completed, 0U);
}

TEST_F(StoreTest, ADatabaseOfAnotherSpecIsRefusedUntouched) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  { Store s(path("r.db"), spec); }
  std::string other = tiny_spec;
  other.replace(other.find("runs = 3"), 8, "runs = 2");  // fewer runs: no extension (test_store_extend.cpp)
  const ExperimentSpec spec2 = parse_spec(other, "other.toml");
  const std::string before = bytes(path("r.db"));
  const std::string e = error_of([&] { Store s(path("r.db"), spec2); });
  EXPECT_NE(e.find("holds experiment 'tiny' of another spec"), std::string::npos) << e;
  EXPECT_NE(e.find("it has 3 runs and this spec 2"), std::string::npos) << e;
  EXPECT_EQ(bytes(path("r.db")), before);
}

TEST_F(StoreTest, CorruptOrForeignFilesAreRefusedUntouched) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  { std::ofstream(path("junk.db")) << "this is not a database, just forty bytes of text..........\n"; }
  const std::string junk = bytes(path("junk.db"));
  EXPECT_NE(error_of([&] { Store s(path("junk.db"), spec); }).find("not a SQLite database"), std::string::npos);
  EXPECT_EQ(bytes(path("junk.db")), junk);
  {
    sql::Database other(path("other.db"), sql::Database::Mode::read_write_create);
    other.exec("CREATE TABLE t (x INTEGER)");
  }
  const std::string foreign = bytes(path("other.db"));
  EXPECT_NE(error_of([&] { Store s(path("other.db"), spec); }).find("not a swarmbench results database"),
            std::string::npos);
  EXPECT_EQ(bytes(path("other.db")), foreign);
  // A real results file cut short.
  { Store s(path("cut.db"), spec); }
  const std::string full = bytes(path("cut.db"));
  { std::ofstream(path("cut.db"), std::ios::binary | std::ios::trunc) << full.substr(0, full.size() / 2); }
  EXPECT_FALSE(error_of([&] { Store s(path("cut.db"), spec); }).empty());
}

TEST_F(StoreTest, UnwritablePathsAreRefused) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  EXPECT_NE(error_of([&] { Store s("/nonexistent-dir/r.db", spec); }).find("--db: cannot create /nonexistent-dir/r.db"),
            std::string::npos);
  EXPECT_NE(error_of([&] { Store s(dir_.string(), spec); }).find("is a directory"), std::string::npos);
  EXPECT_NE(error_of([&] { open_results(path("none.db")); }).find("no results database"), std::string::npos);
}

}  // namespace
}  // namespace swarmbench
