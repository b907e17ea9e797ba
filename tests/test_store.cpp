#include "experiments/store.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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

// Checked against the recording itself, not through the rows the store writes.
TEST_F(StoreTest, TrajectoriesHoldEveryValueAnAuditNeeds) {
  // greedy runs into boxes: a run with collisions, and robots captured before the end
  const ExperimentSpec spec = parse_spec(
      "name = \"crowded\"\nruns = 1\nmaster_seed = 4\n[world]\nrobots = 3\nobstacles = 12\nhorizon = 25\n"
      "[[algorithms]]\nname = \"greedy\"\n",
      "crowded.toml");
  constexpr std::size_t task = 0;
  { Store(path("r.db"), spec).save(run_task(spec, task, true)); }
  const Recording rec = *run_task(spec, task, true).recording;
  ASSERT_GE(rec.collisions.size(), 2U);
  constexpr double null = std::numeric_limits<double>::quiet_NaN();
  const auto same = [](double a, double b) {
    return std::isnan(a) ? std::isnan(b) : std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  sql::Database db = open_results(path("r.db"));
  sql::Statement q(db, "SELECT t, kind, id, x, y, captured, vx, vy, side, heading, delta, to_x, to_y FROM trajectories "
                       "WHERE task_id = ?");
  q.bind(1, std::int64_t{task});
  std::size_t rows = 0;
  std::size_t decided = 0;
  std::size_t undecided = 0;
  while (q.step()) {
    ++rows;
    const auto t = static_cast<std::size_t>(q.integer(0));
    const std::string kind = q.text(1);
    const auto i = static_cast<std::size_t>(q.integer(2));
    const Frame& f = rec.frames.at(t);
    std::array<double, 10> expect{};
    if (kind == "box") {
      expect = {f.boxes[i].x(), f.boxes[i].y(), 0, f.box_velocities[i].x(), f.box_velocities[i].y(), rec.box_sides[i],
                null, null, null, null};
    } else if (kind == "goal") {
      expect = {f.goals[i].x(), f.goals[i].y(), static_cast<double>(f.captured[i]), f.goal_velocities[i].x(),
                f.goal_velocities[i].y(), null, null, null, null, null};
    } else {
      ASSERT_EQ(kind, "robot");
      const bool decides = t < rec.decisions.size() && !std::isnan(rec.decisions[t].heading[i]);
      const Decision& d = rec.decisions[std::min(t, rec.decisions.size() - 1)];
      expect = {f.robots[i].x(), f.robots[i].y(), static_cast<double>(f.captured[i]), null, null, null,
                decides ? d.heading[i] : null, decides ? d.delta[i] : null, decides ? d.proposed[i].x() : null,
                decides ? d.proposed[i].y() : null};
      ++(decides ? decided : undecided);
    }
    for (int c = 0; c < 10; ++c) {
      const double stored = q.is_null(3 + c) ? null : q.real(3 + c);
      EXPECT_TRUE(same(stored, expect[static_cast<std::size_t>(c)])) << "t=" << t << " " << kind << "[" << i << "]."
                                                                     << q.column_name(3 + c) << " " << stored;
    }
  }
  EXPECT_EQ(rows, rec.frames.size() * (3 + 3 + 12));
  EXPECT_GT(decided, 0U);
  EXPECT_GT(undecided, 3U);  // the last frame's robots, and captured ones

  sql::Statement count(db, "SELECT count(*) FROM collisions WHERE task_id = ?");
  count.bind(1, std::int64_t{task});
  ASSERT_TRUE(count.step());
  EXPECT_EQ(static_cast<std::size_t>(count.integer(0)), rec.collisions.size());
  sql::Statement one(db, "SELECT blocked FROM collisions WHERE task_id = ? AND step = ? AND robot = ? AND kind = ? AND "
                         "other = ?");
  for (const Collision& c : rec.collisions) {
    one.bind(1, std::int64_t{task}).bind(2, std::int64_t{c.step}).bind(3, std::int64_t{c.robot});
    one.bind(4, std::string(collision_kind_name(c.kind))).bind(5, std::int64_t{c.other});
    ASSERT_TRUE(one.step()) << c.step << " " << c.robot << " " << collision_kind_name(c.kind) << " " << c.other;
    EXPECT_EQ(one.integer(0), c.blocked ? 1 : 0);
    one.reset();
  }
}

TEST_F(StoreTest, AnOlderSchemaIsRefusedUntouched) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  { Store s(path("r.db"), spec); }
  {
    sql::Database db(path("r.db"), sql::Database::Mode::read_write_create);
    sql::Statement(db, "UPDATE meta SET value = ? WHERE key = 'schema_version'")
        .bind(1, std::to_string(results_schema_version - 1))
        .run();
  }
  const std::string before = bytes(path("r.db"));
  const std::string why = fmt::format("r.db has results schema {}; this build reads {}", results_schema_version - 1,
                                      results_schema_version);
  for (const std::string& e : {error_of([&] { Store s(path("r.db"), spec); }), error_of([&] { open_results(path("r.db")); })}) {
    EXPECT_NE(e.find(why), std::string::npos) << e;
    EXPECT_NE(e.find(": `swarmbench migrate " + path("r.db") + "` upgrades it in place"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_EQ(bytes(path("r.db")), before);
}

// migrate upgrades the schemas it knows; any other it refuses, the file untouched.
TEST_F(StoreTest, MigrateRefusesWhatItCannotUpgradeUntouched) {
  const ExperimentSpec spec = parse_spec(tiny_spec, "tiny.toml");
  { Store s(path("r.db"), spec); }
  EXPECT_EQ(migrate_results(path("r.db")), results_schema_version);
  for (const int schema : {oldest_migratable_schema - 1, results_schema_version + 1}) {
    {
      sql::Database db(path("r.db"), sql::Database::Mode::read_write_create);
      sql::Statement(db, "UPDATE meta SET value = ? WHERE key = 'schema_version'").bind(1, std::to_string(schema)).run();
    }
    const std::string before = bytes(path("r.db"));
    const std::string e = error_of([&] { migrate_results(path("r.db")); });
    EXPECT_NE(e.find(fmt::format("r.db has results schema {}; this build reads {}", schema, results_schema_version)),
              std::string::npos)
        << e;
    EXPECT_EQ(e.find("swarmbench migrate"), std::string::npos) << e;  // no hint it cannot keep
    EXPECT_EQ(bytes(path("r.db")), before);
  }
  {
    std::ofstream(path("text.db")) << "not a database";
  }
  EXPECT_NE(error_of([&] { migrate_results(path("text.db")); }).find("is not a SQLite database"), std::string::npos);
  EXPECT_NE(error_of([&] { migrate_results(path("none.db")); }).find("no results database at"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("none.db")));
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
